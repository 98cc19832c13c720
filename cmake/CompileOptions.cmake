# One INTERFACE target carries the project's warnings and sanitizer flags.
# Every target of our own links it; third-party headers come in as SYSTEM includes,
# so -Werror applies to our code alone.
add_library(acrl_options INTERFACE)
target_compile_options(acrl_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Werror)
target_include_directories(acrl_options INTERFACE ${PROJECT_SOURCE_DIR})

if(ACRL_SANITIZE)
  target_compile_options(acrl_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(acrl_options INTERFACE -fsanitize=address,undefined)
endif()

if(ACRL_SANITIZE_THREAD)
  if(ACRL_SANITIZE)
    message(FATAL_ERROR "ACRL_SANITIZE and ACRL_SANITIZE_THREAD need separate build folders")
  endif()
  target_compile_options(acrl_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(acrl_options INTERFACE -fsanitize=thread)
endif()
