"""ArtiBrain: task reasoner, verifier and controllers, above models, envs and the memory bank."""
