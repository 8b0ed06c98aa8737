<?xml version="1.0" encoding="UTF-8" ?>
<!--
  QoS of the shoal processes (Fast DDS 2.9 XML). Loaded by every shoal program
  (--qos FILE, else FASTDDS_DEFAULT_PROFILES_FILE, else the copy installed next
  to the binaries). The C++ code refers to these profile names only.

  transport: Fast DDS's default (SHM + UDP) unless a process is given
    the transport option. UDPv4 only (launch-local.sh --transport udp, what
    deploy/bench.sh uses, and the Discovery Server profile above 48 agents)
    is faster, measured by deploy/bench.sh, lock-step at N = 13:
    SHM + UDP about 550 steps/s, UDP only about 800 reliable / 1040
    best-effort; at N = 128 SHM aborted processes (boost mutex timeouts).
    Socket buffers 4 MiB (the largest net.core.rmem_max/wmem_max allows
    here; the default ones dropped replies at N = 256).
  control: rt/shoal/agent_<id>/sensor and rt/shoal/agent_<id>/cmd. Best-effort,
    volatile, keep-last 1: in lock-step at most one sample is ever
    outstanding, and a lost one is repaired by shoal's own protocol (the world
    sends a view again every 2x the last loss-free step, 20-500 ms, c06b5a0; a
    repeated view gets the same answer; end markers are repeated until each
    agent left), so runs stay byte-identical; in real time only the latest
    view or command matters. Measured (bench.sh, UDP, N = 13 / 32): about
    1040 / 300 steps/s against 815 / 250 with reliable. Before c06b5a0,
    best-effort stalled under 10 % datagram loss (the resend waits doubled).
  record: rt/shoal/world/state, rt/shoal/world/run, rt/shoal/world/end and
    rt/shoal/agent_<id>/debug, read by the observer. Reliable, transient-local,
    keep-all with no sample limit, so a late or restarted observer still gets
    the whole run while the writer lives.
  record samples are allocated at their real size (DYNAMIC_REUSABLE): the
    preallocated pool sized for the types' worst case cost the world 39 MiB
    PSS at 1200 steps (measure_run.sh: 150 -> 105 MiB in all, same speed).
  Every writer: no heartbeat piggybacked on each sample (readers would answer
    each one with an ACKNACK); the periodic heartbeat (100 ms) collects the
    acknowledgements. Measured: about 15 % more lock-step steps/s at N = 13.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="shoal_participant">
      <rtps>
        <!-- also given to the UDP transport that the transport option udp builds -->
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
        <builtin>
          <discovery_config>
            <!-- a crashed peer is dropped after 4 s instead of the default 20 s -->
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="shoal_control_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
      <times>
        <!-- a lost datagram is repaired within 100 ms, not the default 3 s -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="shoal_control_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="shoal_record_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="shoal_record_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
