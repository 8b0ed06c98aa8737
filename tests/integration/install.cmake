# Installing shoal: every program's --version and --help; the installed CMake
# package used by another project; the .deb packages run from an unpacked
# root; the systemd units and their set-up from a swarm manifest.
shoal_shell_test(install_version_help install/version_help.sh LABELS install TIMEOUT 60)
shoal_shell_test(install_consumer install/consumer.sh LABELS install TIMEOUT 300)
shoal_shell_test(install_deb install/deb.sh LABELS install TIMEOUT 240)
shoal_shell_test(install_manifest_cli install/manifest_cli.sh LABELS install TIMEOUT 60)
shoal_shell_test(install_systemd_units install/systemd_units.sh LABELS install TIMEOUT 120)
