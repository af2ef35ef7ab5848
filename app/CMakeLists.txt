# (app) targets added as the folder fills
