# INTERFACE targets carrying build policy; every slosh target links them.

add_library(slosh_warnings INTERFACE)
add_library(slosh::warnings ALIAS slosh_warnings)
target_compile_options(slosh_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                                                -Wnull-dereference -Wdouble-promotion -Wformat=2)
if(SLOSH_WERROR)
  target_compile_options(slosh_warnings INTERFACE -Werror)
endif()

add_library(slosh_sanitizers INTERFACE)
add_library(slosh::sanitizers ALIAS slosh_sanitizers)
if(SLOSH_SANITIZE)
  # -fno-sanitize=vptr: UBSan's vptr check reports a false "downcast of address ... which does not point to
  # an object of type 'forward_task_bypass'" inside oneTBB's own flow-graph headers (_flow_graph_impl.h,
  # a static_cast between its task types); every other UBSan check stays on.
  target_compile_options(slosh_sanitizers INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(slosh_sanitizers INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr)
endif()

if(SLOSH_FUZZ)
  # libFuzzer instruments every library (coverage feedback) without linking its main; fuzz/ executables add
  # -fsanitize=fuzzer. The sanitizer set is the SLOSH_SANITIZE one (see there for -fno-sanitize=vptr).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLOSH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(slosh_sanitizers INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g)
  target_link_options(slosh_sanitizers INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# Code generation: portable by default (x86-64-v2, SSE4.2); SLOSH_NATIVE opts into -march=native.
# Hot loops that gain from AVX2/AVX-512 use function multi-versioning (target_clones) for runtime dispatch.
add_library(slosh_codegen INTERFACE)
add_library(slosh::codegen ALIAS slosh_codegen)
if(SLOSH_NATIVE)
  target_compile_options(slosh_codegen INTERFACE -march=native)
endif()
target_compile_features(slosh_codegen INTERFACE cxx_std_20)

# slosh_add_library(NAME SOURCES...) : a component library with include/ as its public headers.
function(slosh_add_library name)
  add_library(slosh_${name} ${ARGN})
  add_library(slosh::${name} ALIAS slosh_${name})
  target_include_directories(slosh_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(slosh_${name} PUBLIC slosh::common PRIVATE slosh::warnings)
endfunction()
