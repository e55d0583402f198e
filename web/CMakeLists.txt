# gyrocomp_web_assets: the console's pages, scripts and styles (this folder)
# compiled into a byte table, so gyrocomp-server serves them from its own
# binary with no files beside it and no internet.
file(GLOB_RECURSE web_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.html ${CMAKE_CURRENT_SOURCE_DIR}/*.js
  ${CMAKE_CURRENT_SOURCE_DIR}/*.css ${CMAKE_CURRENT_SOURCE_DIR}/*.svg)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cc)
# '|'-separated: a ';' list would be split by the shell.
string(REPLACE ";" "|" web_files_arg "${web_files}")
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUT=${generated} -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          -DFILES=${web_files_arg} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${web_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the console's web assets"
  VERBATIM)
add_library(gyrocomp_web_assets STATIC ${generated})
target_include_directories(gyrocomp_web_assets PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
