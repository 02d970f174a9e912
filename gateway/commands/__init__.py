"""The gateway's `heavylift` subcommands, one module each (see `heavylift.gateway.cli`)."""
