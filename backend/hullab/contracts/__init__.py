"""The typed boundary: pydantic models shared by the API, the job kinds and the CLI.

A contract checks and documents an input (units in every description) and turns it into the
physics object it stands for (``LoadingParams.to_loading``); it imports the physics (and, for
the validation studies, the workbench's catalog and conditions), never the web, the database or
a job kind. ``params/`` holds every job kind's ``<Kind>Params``, ``results/`` its result model;
shared parts live here so that no kind imports another.
"""
