# libFuzzer target of the DDS transport: the JSON and plain-text messages of the command channel.
errand_fuzzer(transport_dds_command_channel SOURCE command_channel_fuzzer.cpp DEPENDS errand::transport_dds
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/command_channel RUNS 20000)
