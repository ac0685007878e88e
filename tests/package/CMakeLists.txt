# The installed package, used as an outside program uses it (examples/ built against a prefix).
add_test(NAME Package.InstalledExampleBuildsAndPassesItsCheck
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_example_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Package.InstalledExampleBuildsAndPassesItsCheck PROPERTIES LABELS package TIMEOUT 600)

# The shared library exports the public API alone (cmake/SightlineLibrary.cmake).
add_test(NAME Package.SharedLibraryExportsOnlyThePublicApi
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols_test.sh $<TARGET_FILE:sightline_library>)
set_tests_properties(Package.SharedLibraryExportsOnlyThePublicApi PROPERTIES LABELS package TIMEOUT 60)
