# libFuzzer targets (scripts/fuzz runs them). The libraries are built with
# -fsanitize=fuzzer-no-link plus the sanitizers (cmake/CapsizeWarnings.cmake); each target links
# libFuzzer's main. Seed corpora: fuzz/corpus/<target>/.
function(capsize_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  capsize_target_defaults(${name})
endfunction()

capsize_fuzz_target(fuzz_ship_file capsize_cli)
capsize_fuzz_target(fuzz_offsets_csv capsize::ship)
capsize_fuzz_target(fuzz_command_line capsize_cli)
