# Installing shoal: every program's --version and --help.
shoal_shell_test(install_version_help install/version_help.sh LABELS install TIMEOUT 60)
