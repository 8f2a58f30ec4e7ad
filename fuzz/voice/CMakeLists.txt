# libFuzzer target of the voice module: the WAV reader (every RIFF chunk size and format field).
errand_fuzzer(voice_wav SOURCE wav_fuzzer.cpp DEPENDS errand::voice
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/wav RUNS 30000)
