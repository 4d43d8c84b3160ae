<?xml version="1.0" encoding="UTF-8" ?>
<!-- corca with a Fast DDS discovery server instead of multicast discovery: every process is a
     CLIENT of the server started with
       fast-discovery-server -i 0 -l 127.0.0.1 -p 11811
     (package fastdds-tools; use the server machine's address on a real network). A client learns
     only about the endpoints it matches, so a fleet's start-up traffic no longer grows with the
     square of the processes. Use with --transport profile --dds-profile
     deploy/fastdds-discovery-server.xml (docs/dds-runtime.md). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>corca_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="corca_discovery_client" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>corca_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <!-- the prefix fast-discovery-server -i 0 uses -->
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
