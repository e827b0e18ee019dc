"""The training stack: expert data collection (collect), and later the dataset, supervised
training and curriculum distillation."""
