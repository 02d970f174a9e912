"""One module per `heavylift` subcommand.

Each module defines `register(subparsers)`, which adds its parser and sets
`handler=` to a function taking the parsed namespace and returning an exit code.
`gateway.cli` discovers the modules here, so adding a command touches no other file.
"""
