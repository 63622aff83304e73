"""Diffusion maths: noise schedules, forward noising and reverse samplers. No optimizers."""
