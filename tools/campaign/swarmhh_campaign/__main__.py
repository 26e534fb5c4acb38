"""python3 -m swarmhh_campaign: the same as tools/campaign/swarmhh-campaign."""
import sys

from .cli import main

sys.exit(main())
