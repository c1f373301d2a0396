# -DMFP_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for every target.
if(MFP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# -DMFP_FUZZ=ON (clang only): the libFuzzer targets of fuzz/, with every library built for
# coverage-guided fuzzing under AddressSanitizer and UndefinedBehaviorSanitizer.
if(MFP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MFP_FUZZ needs clang (libFuzzer): configure with CXX=clang++ (scripts/fuzz.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
