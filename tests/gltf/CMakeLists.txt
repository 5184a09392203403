# glTF files (core/io/gltf, skewlab_gltf) and `skewlab inspect`, on files the tests write.
add_executable(skewlab_gltf_tests gltf_tests.cpp)
target_link_libraries(skewlab_gltf_tests PRIVATE skewlab_gltf skewlab_doctest_main nlohmann_json::nlohmann_json)
target_include_directories(skewlab_gltf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(skewlab_gltf_tests PRIVATE SKEWLAB_EXE="$<TARGET_FILE:skewlab>")
add_dependencies(skewlab_gltf_tests skewlab)
skewlab_warnings(skewlab_gltf_tests)
doctest_discover_tests(skewlab_gltf_tests TEST_PREFIX "gltf: " PROPERTIES LABELS gltf)
