# Registry of pretrained habi-zoo checkpoints (schema: ../DESIGN section 5, loader: habi_zoo.registry).
# No checkpoint has been trained yet: entries arrive with the trained-zoo issues.
format_version: 1
checkpoints: {}
