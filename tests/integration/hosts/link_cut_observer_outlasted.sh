#!/usr/bin/env bash
# The observer's host partitioned until after the world's end: the record says it is cut short
# (see link_cut.sh).
exec bash "$(dirname "$0")/link_cut.sh" observer_outlasted
