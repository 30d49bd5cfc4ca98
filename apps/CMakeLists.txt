# The `poinsot` executable: one file per subcommand, each registering itself
# (apps/command_registry.h), so adding a subcommand touches no shared file.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(poinsot ${app_sources})
target_link_libraries(poinsot PRIVATE poinsot::synthesis poinsot::closure poinsot::io
  poinsot::geometry nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_features(poinsot PRIVATE cxx_std_20)
install(TARGETS poinsot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
