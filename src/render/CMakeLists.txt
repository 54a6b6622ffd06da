# The render layer writes PNG pictures through libpng and rasterizes in worker threads.
# Include this file from src/CMakeLists.txt after resy_layer() has created resy_render.
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(resy_render PUBLIC PNG::PNG Threads::Threads)
# Without this file the layer still builds, with a minimal uncompressed PNG encoder.
target_compile_definitions(resy_render PRIVATE RESY_HAS_PNG=1)
