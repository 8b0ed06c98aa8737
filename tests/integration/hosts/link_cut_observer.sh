#!/usr/bin/env bash
# The observer's host partitioned from the world's for 8 s and healed (see link_cut.sh).
exec bash "$(dirname "$0")/link_cut.sh" observer
