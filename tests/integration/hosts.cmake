# Networked hosts: three network namespaces on a bridge, world+observer on one, agents
# split over two, UDP only; byte-identical to the single-host run. Need root and iproute2.
shoal_shell_test(hosts_multicast hosts/multicast.sh LABELS hosts TIMEOUT 300)
shoal_shell_test(hosts_discovery_server hosts/discovery_server.sh LABELS hosts TIMEOUT 300)
shoal_shell_test(hosts_initial_peers hosts/initial_peers.sh LABELS hosts TIMEOUT 300)
shoal_shell_test(hosts_secure_multicast hosts/secure_multicast.sh LABELS "hosts;security" TIMEOUT 300)
# A cut link and its repair: an agent host's (agents lost, then rejoined) and the observer's
# host partitioned from the world's (the observer catches up); four hosts, real time.
shoal_shell_test(hosts_link_cut_agents hosts/link_cut_agents.sh LABELS "hosts;faults" TIMEOUT 300)
shoal_shell_test(hosts_link_cut_observer hosts/link_cut_observer.sh LABELS "hosts;faults" TIMEOUT 300)
shoal_shell_test(hosts_link_cut_observer_outlasted hosts/link_cut_observer_outlasted.sh LABELS "hosts;faults" TIMEOUT 300)
# Scaled out: deploy/scaleout.sh with 4 simulated agent hosts of 16 agents and two redundant
# Discovery Servers (docs/scaleout.md has the 8 x 128 run).
shoal_shell_test(hosts_scaleout hosts/scaleout.sh LABELS hosts TIMEOUT 120)
# deploy/hosts/launch-host.sh options, each shown doing what its --help says: --mcap (run.mcap
# through the MCAP reference reader), --anonymous-names (participant names in discovery),
# --world-grace (network namespaces: a cut link outlasting the DDS lease, within and past the grace).
shoal_shell_test(hosts_launch_host_mcap hosts/launch_host_mcap.sh LABELS "hosts;viz" TIMEOUT 120)
set_tests_properties(hosts_launch_host_mcap PROPERTIES SKIP_RETURN_CODE 77)
shoal_shell_test(hosts_launch_host_anonymous_names hosts/launch_host_anonymous_names.sh LABELS "hosts;security" TIMEOUT 120)
shoal_shell_test(hosts_launch_host_world_grace hosts/launch_host_world_grace.sh LABELS "hosts;faults" TIMEOUT 180)
