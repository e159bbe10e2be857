<CycloneDDS xmlns="https://cdds.io/config">
  <!--
    antsar's Cyclone DDS 0.10 configuration. Embedded into antsar_dds at
    build time; every process passes it to dds_create_domain() explicitly
    (antsar::dds::config_xml()), so nothing depends on CYCLONEDDS_URI.

    Loopback only: the one interface is "lo", never the machine's default
    interface. Linux delivers multicast on lo although the interface flag
    says otherwise; multicast="true" tells Cyclone to use it. Multicast
    discovery on lo scales better than unicast peers (see
    /work/shared/CYCLONEDDS.md and launcher/dds/tools/probe.cc).

    The two antsar comments below are markers that config_xml() replaces
    (loss injection, tracing); keep them.
  -->
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <EnableMulticastLoopback>true</EnableMulticastLoopback>
    </General>
    <Discovery>
      <!-- Multicast discovery: no participant index, no port probing.
           config_xml() replaces this for star discovery (a run's
           processes: see launcher/dds/config.h, Discovery::Star). -->
      <ParticipantIndex>none</ParticipantIndex>
      <!--antsar:discovery-->
      <!-- Fixed ports are 7400 + 100 * domain id (+0 SPDP, +1 data
           multicast; unicast sockets are ephemeral). With the standard
           gain of 250, domain ids above 101 land in Linux's ephemeral port
           range (32768-60999), where any process's unicast socket may
           already hold the port: seen here as "failed to bind to
           ANY:33900: address in use" for domain 106. With 100, every
           domain id (0..230) stays below 30500. -->
      <Ports>
        <DomainGain>100</DomainGain>
      </Ports>
      <!-- Participant lease (the DDS default). A killed process's
           participant, and so its matches, go away after this; its
           writers' liveliness (AgentStatus: 1 s) tells much sooner.
           30 s measured no faster. -->
      <LeaseDuration>10 s</LeaseDuration>
      <!-- Periodic SPDP (default 80 % of the lease): a lost SPDP packet
           (loss injection, a full socket buffer) delays a pair's discovery
           until the next one. Cheap: known peers do not answer it. -->
      <SPDPInterval>5 s</SPDPInterval>
    </Discovery>
    <Internal>
      <!-- Measured with antsar_dds_probe, 100 processes on 2 cores (see the
           numbers in launcher/dds/tools/probe.cc): -->
      <!-- One receive thread per process, in select() over every socket:
           with all-to-all multicast discovery true was 30-60 % slower to
           match 100 processes. Star discovery (config_xml) sets true. -->
      <MultipleReceiveThreads>false</MultipleReceiveThreads>
      <!-- Bursts of discovery traffic: ask for a large socket buffer
           (net.core.rmem_max, 4 MiB here, caps it), accept what is given.
           The 1 MiB default dropped datagrams. -->
      <SocketReceiveBufferSize min="default" max="4MiB"/>
      <!-- The biggest lever: with the default 256 the receive thread
           blocks on a full delivery queue during discovery, the socket
           overflows (10^5-10^6 drops per run) and retransmits snowball.
           Discovery of 100 processes: 15 s -> 8 s. -->
      <DeliveryQueueMaxSamples>4096</DeliveryQueueMaxSamples>
      <!-- Fewer heartbeats (and the ACKNACKs they ask for) from the
           discovery writers of 100 participants: 8 s -> 6 s. The cost: a
           lost reliable sample that no later sample follows is repaired
           about one interval later: config_xml(permille_loss > 0) makes
           it 50 ms (ConfigOptions::heartbeat_interval overrides). -->
      <HeartbeatInterval>500 ms</HeartbeatInterval>
      <!--antsar:internal-->
    </Internal>
    <!--antsar:domain-->
  </Domain>
</CycloneDDS>
