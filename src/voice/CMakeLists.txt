# errand_voice: spoken commands in (pocketsphinx with a grammar generated from the lexicon) and
# spoken answers out (espeak-ng), with the audio plumbing between them: WAV files, noise, the
# capture device and the voice activity detection that cuts one utterance per command.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
# Debian 12's sphinxbase.pc names /usr/include/sphinxbase, which the package does not ship (its
# headers are under the multiarch folder), so an imported target would fail to generate: keep only
# the include folders that exist.
add_library(errand_pocketsphinx INTERFACE)
foreach(folder ${POCKETSPHINX_INCLUDE_DIRS})
  if(EXISTS "${folder}")
    target_include_directories(errand_pocketsphinx SYSTEM INTERFACE "${folder}")
  endif()
endforeach()
target_link_libraries(errand_pocketsphinx INTERFACE ${POCKETSPHINX_LINK_LIBRARIES})
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)

# Every source file under src/ belongs to the library, so adding a file needs no edit here.
file(GLOB voice_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(voice_sources)
  errand_module(voice SOURCES ${voice_sources}
    DEPENDS errand::common errand::language nlohmann_json::nlohmann_json
            errand_pocketsphinx PkgConfig::ESPEAK_NG PkgConfig::ALSA)
  # Where Debian's packages put the acoustic model and espeak-ng's data; errand looks there
  # unless ERRAND_SPEECH_MODEL says otherwise.
  pkg_get_variable(POCKETSPHINX_MODEL_DIR pocketsphinx modeldir)
  if(NOT POCKETSPHINX_MODEL_DIR)
    set(POCKETSPHINX_MODEL_DIR /usr/share/pocketsphinx/model)
  endif()
  target_compile_definitions(errand_voice PUBLIC ERRAND_POCKETSPHINX_MODEL_DIR="${POCKETSPHINX_MODEL_DIR}")
endif()

file(GLOB voice_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(voice_sources AND voice_test_sources)
  errand_tests(voice SOURCES ${voice_test_sources} DEPENDS errand::voice)
endif()
