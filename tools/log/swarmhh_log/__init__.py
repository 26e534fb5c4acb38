"""swarmhh-log: a swarmhh-sim telemetry log (telemetry.lcmlog) per channel as
CSV or JSON lines, in simulated time. reader.py reads and decodes the log,
output.py writes rows, cli.py is the command (tools/swarmhh-log)."""
