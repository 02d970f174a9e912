"""The simulated vessel's `heavylift` subcommands, one module each (see `heavylift.gateway.cli`)."""
