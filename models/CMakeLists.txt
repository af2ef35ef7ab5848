# (models) targets added as the folder fills
