"""Running models: specs resolved through the registry, the on-disk cache, the executor, progress."""
