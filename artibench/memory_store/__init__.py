"""ArtiBench room: memory_store."""
