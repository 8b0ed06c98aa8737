# Networked hosts: three network namespaces on a bridge, world+observer on one, agents
# split over two, UDP only; byte-identical to the single-host run. Need root and iproute2.
shoal_shell_test(hosts_multicast hosts/multicast.sh LABELS hosts TIMEOUT 300)
shoal_shell_test(hosts_discovery_server hosts/discovery_server.sh LABELS hosts TIMEOUT 300)
shoal_shell_test(hosts_initial_peers hosts/initial_peers.sh LABELS hosts TIMEOUT 300)
shoal_shell_test(hosts_secure_multicast hosts/secure_multicast.sh LABELS "hosts;security" TIMEOUT 300)
