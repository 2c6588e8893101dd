<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only Cyclone DDS: no multicast, no packet leaves 127.0.0.1.
     Every hydestoc process uses it (set through CYCLONEDDS_URI by the launch
     scripts and tests; a node that finds CYCLONEDDS_URI unset sets it to
     this file itself). Spanning hosts needs a configuration of your own. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <SharedMemory>
      <Enable>false</Enable>
    </SharedMemory>
  </Domain>
</CycloneDDS>
