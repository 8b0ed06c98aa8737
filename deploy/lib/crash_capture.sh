# Backtraces of shoal processes that crash or hang (sourced; functions only).
# A process started through shoal_exec_with_cores runs in a core directory of
# its own with core dumps enabled (the kernel's core_pattern "core" or
# "core.%p" puts the core there); when it dies of a core-dumping signal,
# shoal_backtrace_from_core writes gdb's "thread apply all bt" of the core
# next to its log, and removes the core (SHOAL_KEEP_CORES=1 keeps it). A
# process that will not end is attached to (shoal_backtrace_live) before it is
# killed. Without gdb, or with a core_pattern that pipes cores elsewhere, they
# say so and write nothing.

# Runs in the caller's subshell: cd DIR, allow cores, exec CMD (the pid stays CMD's).
shoal_exec_with_cores() {  # DIR CMD...
  local dir=$1
  shift
  cd "$dir" || exit 1
  ulimit -c unlimited 2> /dev/null || ulimit -c "$(ulimit -Hc)" 2> /dev/null || true
  exec "$@"
}

# True when exit code RC means death by a signal whose default action dumps core
# (SIGQUIT, SIGILL, SIGTRAP, SIGABRT, SIGBUS, SIGFPE, SIGSEGV, SIGSYS).
shoal_crash_signal() {  # RC
  case $1 in
    131 | 132 | 133 | 134 | 135 | 136 | 139 | 159) return 0 ;;
    *) return 1 ;;
  esac
}

# gdb's backtrace of every thread of PROG's core in DIR into OUT; prints OUT's
# first lines (the crashing thread) on stderr. Returns 1 when there is no core
# or no gdb.
shoal_backtrace_from_core() {  # PROG DIR OUT
  local prog=$1 dir=$2 out=$3 core
  core=$(ls -t "$dir"/core* 2> /dev/null | head -n 1)
  if [[ -z $core ]]; then
    echo "no core in $dir (core_pattern: $(cat /proc/sys/kernel/core_pattern 2> /dev/null))" > "$out"
    return 1
  fi
  if ! command -v gdb > /dev/null; then
    echo "gdb not installed: core kept at $core" > "$out"
    return 1
  fi
  # The crashing thread first (gdb selects it), then all of them.
  timeout 120 gdb -q -batch -nx -ex 'set pagination off' -ex 'echo --- crashing thread\n' -ex bt \
    -ex 'echo --- all threads\n' -ex 'thread apply all bt' "$prog" "$core" > "$out" 2>&1
  [[ ${SHOAL_KEEP_CORES:-0} == 1 ]] || rm -f "$core"
  sed -n '/^--- crashing thread/,/^--- all threads/p' "$out" | head -n 30 >&2
  return 0
}

# gdb's backtrace of every thread of the running process PID into OUT.
shoal_backtrace_live() {  # PID OUT
  local pid=$1 out=$2
  command -v gdb > /dev/null || { echo "gdb not installed" > "$out"; return 1; }
  timeout 60 gdb -q -batch -nx -p "$pid" -ex 'set pagination off' -ex 'thread apply all bt' > "$out" 2>&1
}
