<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on this machine only: the loopback interface, no multicast, discovery by unicast
     to 127.0.0.1. errand's tests run with CYCLONEDDS_URI pointing here, each test on a domain of
     its own, so they can run in parallel and never send a packet off the machine. To try errand's
     processes on one computer, point CYCLONEDDS_URI at this file (file:///path/to/this.xml). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- One index per process: a test runs up to about ten errand processes at once. -->
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
