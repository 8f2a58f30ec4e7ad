# The readers of RoboCup@Home arena files (names.md, room_names.md, location_names.md,
# objects.md, the rooms JSON) and of the arena data tables: any input is a LoadError or a result,
# never a crash or a hang. The first byte of an input picks the reader; the seed corpus holds the
# real Incheon 2026 files behind their reader's byte.
errand_fuzzer(arena_files SOURCE arena_files_fuzzer.cpp DEPENDS errand::arena
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/arena_files RUNS 20000)
