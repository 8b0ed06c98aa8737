#!/usr/bin/env bash
# An agent host's link cut for 8 s mid-run and restored (see link_cut.sh).
exec bash "$(dirname "$0")/link_cut.sh" agents
