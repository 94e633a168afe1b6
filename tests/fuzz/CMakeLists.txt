# libFuzzer targets, one per reader of hand-written or foreign files. Built only with
# -DOCTAMP_FUZZ=ON and clang, in a build of its own (scripts/fuzz.sh): every target of that
# build carries coverage instrumentation, AddressSanitizer and UBSan.
foreach(_reader pddl plan knowledge_base primitive_text scenario schema_database)
  add_executable(fuzz_${_reader} fuzz_${_reader}.cpp)
  target_link_libraries(fuzz_${_reader} PRIVATE octamp::core octamp_warnings)
  target_compile_definitions(fuzz_${_reader} PRIVATE OCTAMP_SOURCE_DIR="${OCTAMP_SOURCE_ROOT}")
  target_link_options(fuzz_${_reader} PRIVATE -fsanitize=fuzzer)
endforeach()
