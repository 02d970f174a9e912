"""The simulated vessel's `heavylift` subcommands, one module each (see `heavylift.gateway.cli`)."""
# names only (the commands load the plant when they run): base_motion.SEA_STATES, a test keeps them equal
SEA_STATES = ("calm", "moderate", "rough")


def add_sea_state(parser) -> None:
    parser.add_argument("--sea-state", choices=SEA_STATES, default="calm",
                        help="the ship's motion under the base: calm (a still deck), moderate (about sea state 3: "
                             "0.3 m heave, 2 deg roll), rough (about sea state 5: 1 m heave, 5 deg roll); default calm")


def _friction_file(text: str):
    """A readable friction file that parses against the machine description (one line if not)."""
    import argparse

    from heavylift.dbc.machine import load_machine
    from heavylift.gateway.cli_args import InputFile
    from heavylift.gateway.friction_file import FrictionFileError, load_friction_file

    path = InputFile("friction file (.toml)")(text)
    try:
        load_friction_file(path, load_machine())
    except FrictionFileError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    return path


_friction_file.__name__ = "path"


def add_friction_file(parser) -> None:
    parser.add_argument("--friction-file", type=_friction_file, default=None, metavar="FILE.toml",
                        help="the machine's commissioned friction (heavylift commission friction --out FILE.toml), "
                             "as the gateway's [friction] file; default: none, the observer learns from zero")
