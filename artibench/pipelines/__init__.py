"""ArtiBench room: pipelines."""
