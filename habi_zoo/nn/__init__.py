"""Pure ``nn.Module`` building blocks: no optimizers, no environments, no NumPy."""
