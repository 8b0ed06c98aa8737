# A swarm manifest (docs/install.md): three machines, the world and observer on
# one, the static scenario's 13 agents split over two, found through a Fast DDS
# Discovery Server on the first. Check it with `shoal-manifest check FILE`;
# start each host's share with `launch-host.sh --manifest FILE --host NAME`.
domain: 7
scenario: ../scenarios/static.yaml
discovery:
  mode: server
  server: base
  port: 11811
hosts:
  - name: base
    address: 192.168.10.1
    roles: [world, observer]
  - name: robot-a
    address: 192.168.10.11
    roles: [agents]
    agents: 1-7
  - name: robot-b
    address: 192.168.10.12
    roles: [agents]
    agents: 8-13
