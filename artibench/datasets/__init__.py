"""ArtiBench room: datasets."""
