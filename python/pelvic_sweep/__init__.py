"""pelvic_sweep: the Dask driver of `pelvic-assist sweep --engine dask`.

`pelvic-assist sweep SPEC.json --out DIR --engine dask` writes DIR/jobs/<hash>.json and the
list of jobs without a result (DIR/pending.txt), then runs `python -m pelvic_sweep`, which
submits each pending job to a Dask cluster as a task whose input is the job's JSON text and
whose output is the result's JSON text (no shared file system), and writes each result
atomically as DIR/results/<hash>.json. Modules: `task` (what runs on a worker), `driver`
(the client side).
"""
