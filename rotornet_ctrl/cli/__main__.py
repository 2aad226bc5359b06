"""Allow ``python -m rotornet_ctrl.cli``."""

import sys

from rotornet_ctrl.cli import main

sys.exit(main())
