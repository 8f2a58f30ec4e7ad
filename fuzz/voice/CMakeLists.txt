# libFuzzer targets of the voice module: the WAV reader (every RIFF chunk size and format field)
errand_fuzzer(voice_wav SOURCE wav_fuzzer.cpp DEPENDS errand::voice
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/wav RUNS 30000)
# ... and the language file's spoken shapes, loaded and made into the speech grammar.
errand_fuzzer(voice_spoken SOURCE spoken_fuzzer.cpp DEPENDS errand::voice
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/spoken RUNS 20000)
# ... and the language model's templates of everyday wording, loaded and sampled into sentences.
errand_fuzzer(voice_templates SOURCE templates_fuzzer.cpp DEPENDS errand::voice
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/templates RUNS 5000)
# ... and speaker adaptations (MLLR transforms), read before pocketsphinx is given them.
errand_fuzzer(voice_mllr SOURCE mllr_fuzzer.cpp DEPENDS errand::voice
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/mllr RUNS 20000)
