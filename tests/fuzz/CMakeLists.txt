# Fuzz driver for controller + safety layer (docs/safety.md, "Fuzzing"). A seeded generator
# of random and malformed ticks, no libFuzzer needed; ctest runs 10^6 inputs in the optimised
# build and 10^5 under the sanitizers (about ten times slower there).
add_executable(safety_fuzz safety_fuzz_main.cpp)
target_link_libraries(safety_fuzz PRIVATE bodyfollow::core)
bodyfollow_apply_flags(safety_fuzz)
if(BODYFOLLOW_SANITIZE)
  set(BODYFOLLOW_FUZZ_INPUTS 100000)
else()
  set(BODYFOLLOW_FUZZ_INPUTS 1000000)
endif()
add_test(NAME safety_fuzz COMMAND safety_fuzz --inputs ${BODYFOLLOW_FUZZ_INPUTS} --seed 1)
set_tests_properties(safety_fuzz PROPERTIES TIMEOUT 300)
