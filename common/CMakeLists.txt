# Small pieces every library shares: input errors, strict JSON reading, atomic files, hashing, progress.
find_package(Git QUIET)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.hpp @ONLY)
set(_git_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.cpp)
set(_git_commit_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_git_commit_cpp} -DGIT=${GIT_EXECUTABLE}
                     -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_git_commit_args})  # exists before the first build
add_custom_target(bullgear_git_commit COMMAND ${CMAKE_COMMAND} ${_git_commit_args} BYPRODUCTS ${_git_commit_cpp}
                  COMMENT "bullgear: recording the git commit" VERBATIM)

file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(common ${common_sources} ${_git_commit_cpp})
# Regenerated at every commit: compiled on its own, so a new commit does not recompile a unity batch.
set_source_files_properties(${_git_commit_cpp} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(bullgear::common ALIAS common)
add_dependencies(common bullgear_git_commit)
# Build tree: the source root (headers "gear_dyn/...", facades "bullgear/...") and the generated
# version header. Installed: <prefix>/include/bullgear holds the library folders as in the source
# tree, so that the same "gear_dyn/simulation.hpp" includes work; <prefix>/include the facades.
target_include_directories(common PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bullgear> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(common PUBLIC nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
set_target_properties(common PROPERTIES OUTPUT_NAME bullgear_common EXPORT_NAME common
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
