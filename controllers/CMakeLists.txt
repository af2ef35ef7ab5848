# (controllers) targets added as the folder fills
