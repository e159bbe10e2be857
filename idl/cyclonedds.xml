<CycloneDDS xmlns="https://cdds.io/config">
  <!--
    antsar's Cyclone DDS 0.10 configuration. Embedded into antsar_dds at
    build time; every process passes it to dds_create_domain() explicitly
    (antsar::dds::config_xml()), so nothing depends on CYCLONEDDS_URI.

    Loopback only: the one interface is "lo", never the machine's default
    interface. Linux delivers multicast on lo although the interface flag
    says otherwise; multicast="true" tells Cyclone to use it. Multicast
    discovery on lo scales better than unicast peers (see
    /work/shared/CYCLONEDDS.md and idl/tools/probe.cc).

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
      <!-- Multicast discovery: no participant index, no port probing. -->
      <ParticipantIndex>none</ParticipantIndex>
      <!-- Fewer periodic SPDP announcements; dead processes are found by
           the writers' liveliness lease (AgentStatus, 1 s), not by this. -->
      <LeaseDuration>30 s</LeaseDuration>
    </Discovery>
    <Internal>
      <!-- One receive thread per process instead of several. -->
      <MultipleReceiveThreads>false</MultipleReceiveThreads>
      <!-- Bursts of discovery traffic from ~100 processes: ask for a large
           buffer (net.core.rmem_max caps it), accept whatever is given. -->
      <SocketReceiveBufferSize min="default" max="4MiB"/>
      <!--antsar:internal-->
    </Internal>
    <!--antsar:domain-->
  </Domain>
</CycloneDDS>
