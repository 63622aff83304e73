"""The offline algorithms: DQL (diffusion policy), DV (diffusion planner), HI (habitual inference)."""
