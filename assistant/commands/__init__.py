"""CLI subcommands: each a thin wrapper over importable functions; `run(args, config) -> exit code`."""
