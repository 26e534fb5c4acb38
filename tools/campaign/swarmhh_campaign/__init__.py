"""swarmhh experiment campaigns: campaign files, a resumable parallel runner,
statistics and reports in the thesis's forms.

Modules: spec (campaign files and their validation), simulator (what the
swarmhh-sim binary accepts), store (run folders, manifest, integrity),
execute (one run, shared by every engine), runner (the runner and the local
engine), dask_engine (the Dask engine), remote (a run on a Dask worker that
shares no folder with the client, and its files' way back),
results (loading finished runs), stats (aggregation, Mann-Whitney U, e(t)),
report (Markdown, PNG and HTML), cli (the swarmhh-campaign command).
"""

__version__ = "0.1.0"
