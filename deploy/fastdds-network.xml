<?xml version="1.0" encoding="UTF-8" ?>
<!-- corca over a real network: UDPv4 on every interface, multicast discovery, the 2 s lease of
     the local runs. Use with: corca-agent/corca-simhost/corca-coordinator/corca launch
     --transport profile --dds-profile deploy/fastdds-network.xml (docs/dds-runtime.md). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>corca_udp_all_interfaces</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="corca_network" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>corca_udp_all_interfaces</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
