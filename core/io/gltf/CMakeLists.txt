# skewlab_gltf: glTF 2.0 files into a skewlab Scene (gltf_file.hpp), through Debian's tinygltf.
find_package(TinyGLTF CONFIG REQUIRED)
add_library(skewlab_gltf STATIC gltf_file.cpp)
target_link_libraries(skewlab_gltf PUBLIC skewlab::core PRIVATE TinyGLTF::TinyGLTF)
skewlab_warnings(skewlab_gltf)
