# SPDX-License-Identifier: GPL-3.0-or-later
# One INTERFACE target carries the language level and warning policy for all
# project code; third-party headers are included as SYSTEM and stay quiet.
add_library(loco_flags INTERFACE)
add_library(loco::flags ALIAS loco_flags)
target_compile_features(loco_flags INTERFACE cxx_std_20)
set(CMAKE_CXX_EXTENSIONS OFF)
target_compile_options(loco_flags INTERFACE -Wall -Wextra -Wpedantic -Werror)
# GCC 12 reports false -Wrestrict/-Wstringop-overflow positives inside
# libstdc++'s std::string at -O2 (GCC bugs 105329, 105651); keep them warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(loco_flags INTERFACE -Wno-error=restrict -Wno-restrict -Wno-error=stringop-overflow)
endif()
target_compile_definitions(loco_flags INTERFACE
  QT_NO_KEYWORDS QT_NO_URL_CAST_FROM_STRING
  LOCO_VERSION="${PROJECT_VERSION}")

if(LOCO_SANITIZE)
  set(_loco_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_compile_options(loco_flags INTERFACE ${_loco_san})
  target_link_options(loco_flags INTERFACE ${_loco_san})
endif()

if(LOCO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LOCO_FUZZ needs clang: configure with CXX=clang++ CC=clang")
  endif()
  # Project code gets coverage instrumentation; the fuzz executables add the
  # libFuzzer main themselves (see tests/fuzz).
  target_compile_options(loco_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(loco_flags INTERFACE -fsanitize=address,undefined)
endif()
