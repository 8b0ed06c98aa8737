# DDS-Security: tests/integration/security/. Each makes its own CAs and reserves its own
# domain. The probe-only tests need shoal-secure-probe; the runtime tests need shoal-world,
# shoal-agent, shoal-observer and deploy/launch-local.sh with --secure, and fail (never skip)
# without them.
set(shoal_security_probe_tests
  local_grants         # 2: agent 2 cannot create agent 1's endpoints; every grant exact
  outsider             # 4: no credentials: sees and injects nothing
  forged_permissions   # 5: own-key and rogue-CA permissions refused (CVE-2023-24010 shown)
  revoked_agent        # 6: CRL
  diagnosis)           # likely causes printed for refused participants
set(shoal_security_runtime_tests
  secure_run           # 1: secure 13-agent run byte-identical to plain; cost
  no_local_plugin      # 3: plugin off: the real world refuses to match
  shm_plaintext        # 7: no plaintext sensor payload in /dev/shm
  least_privilege      # per-process credential directories; bundles into fresh directories
  revoked_while_running  # CRL changed mid-run: the world refuses that robot, others unaffected
  separate_users       # --users: one OS user per process, no agent reads another's key
  refused_rejoin)      # agents of another CA refused for 90 s: rejoin, exit 1, no hang or crash
foreach(t IN LISTS shoal_security_probe_tests)
  shoal_shell_test(security_${t} security/${t}.sh LABELS security TIMEOUT 180)
endforeach()
foreach(t IN LISTS shoal_security_runtime_tests)
  shoal_shell_test(security_${t} security/${t}.sh LABELS "security;dds" TIMEOUT 600)
endforeach()
# What an outsider on the network and in DDS learns about roles, with and without anonymous
# participant names and subjects; secure processes keep off /dev/shm. Root, network namespaces.
shoal_shell_test(security_metadata security/metadata.sh LABELS "security;hosts" TIMEOUT 600)
