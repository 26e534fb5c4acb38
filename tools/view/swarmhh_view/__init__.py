"""swarmhh-view: a run's replay as one self-contained HTML page."""
