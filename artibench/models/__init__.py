"""ArtiBench room: models."""
