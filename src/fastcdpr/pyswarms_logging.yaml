# Logging config handed to pyswarms (via LOG_CFG) so that it neither writes report.log
# nor replaces the handlers of the calling program: incremental, it only sets a level.
version: 1
incremental: true
loggers:
  pyswarms:
    level: WARNING
