"""The simulated vessel's `heavylift` subcommands, one module each (see `heavylift.gateway.cli`)."""
# names only (the commands load the plant when they run): base_motion.SEA_STATES, a test keeps them equal
SEA_STATES = ("calm", "moderate", "rough")


def add_sea_state(parser) -> None:
    parser.add_argument("--sea-state", choices=SEA_STATES, default="calm",
                        help="the ship's motion under the base: calm (a still deck), moderate (about sea state 3: "
                             "0.3 m heave, 2 deg roll), rough (about sea state 5: 1 m heave, 5 deg roll); default calm")
