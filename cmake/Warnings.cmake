# Warnings on, and treated as errors, in the project's own targets only.
function(mfp_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror)
endfunction()

# Tests: the same, without -Wconversion (test arithmetic mixes sizes and doubles freely).
function(mfp_set_test_warnings target)
  # -Wno-restrict: GCC 12 reports false positives inside std::string concatenation (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror -Wno-restrict)
endfunction()
