"""The simulated vessel's `heavylift` subcommands, one module each (see `heavylift.gateway.cli`)."""
import argparse

# names only (the commands load the plant when they run): base_motion.SEA_STATES, a test keeps them equal
SEA_STATES = ("calm", "moderate", "rough")


def add_sea_state(parser) -> None:
    parser.add_argument("--sea-state", choices=SEA_STATES, default="calm",
                        help="the ship's motion under the base: calm (a still deck), moderate (about sea state 3: "
                             "0.3 m heave, 2 deg roll), rough (about sea state 5: 1 m heave, 5 deg roll); default calm")


NOMINAL = "nominal"  # --plant-variation: the nominal machine


def variation_seed(text: str) -> int | None:
    """--plant-variation: a seed (a plausible machine drawn from it) or 'nominal' (None)."""
    from heavylift.gateway.cli_args import SEED

    if text == NOMINAL:
        return None
    try:
        return SEED(text)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a variation; expected {NOMINAL!r} or {SEED.expected}") \
            from None


variation_seed.__name__ = "variation"


def add_plant_friction(parser) -> None:
    """--plant-friction FILE.toml: the plant's true friction (sim, plant, experiment, campaign)."""
    from heavylift.gateway.cli_args import InputFile

    parser.add_argument("--plant-friction", type=InputFile("friction file (.toml)"), default=None, metavar="FILE.toml",
                        help="the plant's true friction from a friction file (docs/friction_files.md); drives not "
                             "in it keep the plant's default")


def add_plant_options(parser) -> None:
    """--plant-friction and --plant-variation: the plant's true machine (sim, plant, experiment, ...)."""
    add_plant_friction(parser)
    parser.add_argument("--plant-variation", type=variation_seed, default=None, metavar="SEED",
                        help="a plausible machine drawn from SEED (friction levels +-30 %%, payload mass +-5 %%, "
                             "structural stiffness +-10 %%), independent of --seed; default nominal")


def plant_options(args, machine=None):
    """The (FrictionFile or None, PlantVariation or None) of the parsed options: the file read and
    checked now, so a bad file is one line before any run starts."""
    from heavylift.dbc.machine import load_machine
    from heavylift.virtual_bus.plant.plant_friction import load_plant_friction
    from heavylift.virtual_bus.plant.variation import PlantVariation

    machine = machine if machine is not None else load_machine()
    ff = load_plant_friction(args.plant_friction, machine) if args.plant_friction is not None else None
    variation = PlantVariation.draw(args.plant_variation, machine) if args.plant_variation is not None else None
    return ff, variation


def _friction_file(text: str):
    """A readable friction file that parses against the machine description (one line if not)."""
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
