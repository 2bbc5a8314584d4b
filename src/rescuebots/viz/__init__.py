"""Pictures (matplotlib). Never imported by the core: only the report and the CLI import it."""
