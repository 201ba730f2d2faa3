"""ArtiBench room: envs — ManiSkill3 tasks, procedural assets, cameras, scripted experts."""
