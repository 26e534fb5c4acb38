# sim_host: filled in by later issues (see README).
