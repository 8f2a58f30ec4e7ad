errand_benchmark(transport SOURCES transport_bench.cpp DEPENDS errand::transport errand::transport_dds)
target_compile_definitions(bench_transport PRIVATE
  ERRAND_DDS_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml")
