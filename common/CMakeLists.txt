# common: infrastructure every module uses (all-or-nothing output files, cooperative cancellation,
# string formatting and XML escaping, the output folder lock). Depends on the standard library only.
add_library(tiltwing_common
  atomic_file.cpp
  cancellation.cpp
  decimal_number.cpp
  format.cpp
  output_lock.cpp
  text_file.cpp
  xml_escape.cpp
)
target_include_directories(tiltwing_common PUBLIC ${PROJECT_SOURCE_DIR})
