"""ArtiBench room: viewer."""
