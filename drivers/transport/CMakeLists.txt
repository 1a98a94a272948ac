target_sources(fsae_drivers PRIVATE serial_port.cpp stream_link.cpp tcp_client.cpp)
