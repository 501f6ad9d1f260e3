# Catch2 v2 tests, one executable per unit (tests/<folder>/<unit>_test.cpp), each test case a
# ctest test through catch_discover_tests. Labels: unit (GL-free), gl (needs a headless context),
# app (runs the executables), slow; later: quality, stability.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(cornrow_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(cornrow_catch_main PUBLIC Catch2::Catch2)

add_library(cornrow_test_support STATIC support/volume_writers.cpp support/bad_files.cpp support/dicom_writer.cpp)
target_link_libraries(cornrow_test_support
  PUBLIC cornrow_core Catch2::Catch2 ZLIB::ZLIB
  PRIVATE TIFF::TIFF nlohmann_json::nlohmann_json gdcmMSFF)
target_include_directories(cornrow_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# What scripts/sanitize.sh builds: the executables of the unit and app tests (and, with
# CORNROW_FUZZ, the fuzz targets), not the GL-heavy quality, stability and viewer tests.
add_custom_target(cornrow_sanitized_suite)

function(cornrow_add_test source)
  cmake_parse_arguments(ARG "" "" "LABELS;LIBS" ${ARGN})
  string(REGEX REPLACE "_test\\.cpp$" "" stem "${source}")
  string(REPLACE "/" "_" target "test_${stem}")
  add_executable(${target} ${source} $<TARGET_OBJECTS:cornrow_catch_main>)
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} cornrow_test_support Catch2::Catch2)
  if(ARG_LABELS STREQUAL "unit" OR ARG_LABELS STREQUAL "app")
    add_dependencies(cornrow_sanitized_suite ${target})
  endif()
  # Catch's discovery writes a property's list as separate words, so a test carries one label
  # naming all of its kinds ("quality-slow"): `ctest -L slow` matches it as a regular expression.
  # Cases tagged [stability] in any file also get "-stability", so `ctest -L stability` finds
  # every one of them (each case is still discovered once).
  string(REPLACE ";" "-" labels "${ARG_LABELS}")
  catch_discover_tests(${target} TEST_SPEC "~[stability]" TEST_PREFIX "${stem}: " PROPERTIES LABELS "${labels}")
  catch_discover_tests(${target} TEST_SPEC "[stability]" TEST_PREFIX "${stem}: " PROPERTIES LABELS "${labels}-stability")
endfunction()

cornrow_add_test(core/volume/volume_test.cpp LABELS unit)
cornrow_add_test(core/volume/volume_statistics_test.cpp LABELS unit)
cornrow_add_test(core/volume/texture_data_test.cpp LABELS unit)
cornrow_add_test(core/scene/intensity_window_test.cpp LABELS unit)
cornrow_add_test(core/scene/transfer_function_test.cpp LABELS unit)
cornrow_add_test(core/scene/preintegration_test.cpp LABELS unit)
cornrow_add_test(core/scene/sample_filter_test.cpp LABELS unit)
cornrow_add_test(core/scene/label_layer_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(shaders/shader_composer_test.cpp LABELS unit)
cornrow_add_test(core/image/image_io_test.cpp LABELS unit LIBS TIFF::TIFF ZLIB::ZLIB)
cornrow_add_test(core/image/image_metrics_test.cpp LABELS unit)
cornrow_add_test(datasets/raw_loader_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(datasets/tiff_loader_test.cpp LABELS unit LIBS cornrow_datasets TIFF::TIFF)
cornrow_add_test(datasets/nifti_loader_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(datasets/generators_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(datasets/volume_spec_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(datasets/dicom_loader_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(datasets/nrrd_loader_test.cpp LABELS unit LIBS cornrow_datasets Teem::Teem)
cornrow_add_test(datasets/metaimage_loader_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(datasets/label_table_loader_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(core/scene/camera_test.cpp LABELS unit)
cornrow_add_test(core/scene/render_scale_test.cpp LABELS unit)
cornrow_add_test(core/bricks/brick_order_test.cpp LABELS unit)
cornrow_add_test(core/bricks/brick_layout_test.cpp LABELS unit)
cornrow_add_test(core/mapped_file_test.cpp LABELS unit)
cornrow_add_test(core/atomic_file_test.cpp LABELS unit)
cornrow_add_test(core/input_path_test.cpp LABELS unit)
cornrow_add_test(core/bricks/brick_ranges_test.cpp LABELS unit LIBS cornrow_datasets)
cornrow_add_test(raycaster/brick_proxy_test.cpp LABELS unit LIBS cornrow_ray_geometry)
cornrow_add_test(gradients/gradient_filter_test.cpp LABELS unit LIBS cornrow_gradients cornrow_datasets)
cornrow_add_test(slicer/slice_geometry_test.cpp LABELS unit LIBS cornrow_slice_geometry)
cornrow_add_test(slicer/slice_plan_test.cpp LABELS unit LIBS cornrow_scene_builder cornrow_datasets)
cornrow_add_test(levers/parse_test.cpp LABELS unit LIBS cornrow_levers)
cornrow_add_test(renderer/scene_builder_test.cpp LABELS unit LIBS cornrow_scene_builder)
cornrow_add_test(levers/command_line_test.cpp LABELS unit LIBS cornrow_levers)
cornrow_add_test(levers/round_trip_test.cpp LABELS unit LIBS cornrow_levers)

# The OSMesa context back end: what `cornrow` uses.
cornrow_add_test(core/gl/headless_context_test.cpp LABELS gl LIBS cornrow_context_osmesa)
cornrow_add_test(slicer/slice_renderer_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(raycaster/ray_caster_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(slicer/slice_view_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_slicer cornrow_datasets)
if(CORNROW_BUILD_EGL)
  # The same checks through EGL, linked on their own as `cornrow-egl` is.
  add_executable(test_core_gl_egl_context core/gl/headless_context_test.cpp $<TARGET_OBJECTS:cornrow_catch_main>)
  target_link_libraries(test_core_gl_egl_context PRIVATE cornrow_context_egl cornrow_test_support Catch2::Catch2)
  catch_discover_tests(test_core_gl_egl_context TEST_PREFIX "core/gl/egl_context: " PROPERTIES LABELS "gl")
endif()

# Image quality against the reference, and numerical stability on stiff and extreme cases.
cornrow_add_test(quality/quality_test.cpp LABELS quality LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(quality/stiff_test.cpp LABELS quality slow LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(renderer/orientation_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(renderer/input_formats_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(renderer/labels_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(renderer/layers_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(renderer/shader_features_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(renderer/bricked_test.cpp LABELS gl LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)
cornrow_add_test(stability/stability_test.cpp LABELS stability LIBS cornrow_context_osmesa cornrow_renderer cornrow_datasets)

# The command line as users and scripts meet it: exit codes, messages, output files.
cornrow_add_test(app/cli_test.cpp LABELS app LIBS cornrow_scene_builder)
target_compile_definitions(test_app_cli PRIVATE
  CORNROW_EXE="$<TARGET_FILE:cornrow>" CORNROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CORNROW_EGL_EXE="$<IF:$<BOOL:${CORNROW_BUILD_EGL}>,$<TARGET_FILE_DIR:cornrow>/cornrow-egl,>")
add_dependencies(test_app_cli cornrow)
cornrow_add_test(app/bench_test.cpp LABELS app LIBS cornrow_core)
target_compile_definitions(test_app_bench PRIVATE CORNROW_EXE="$<TARGET_FILE:cornrow>")
add_dependencies(test_app_bench cornrow)
cornrow_add_test(app/readme_test.cpp LABELS app LIBS cornrow_core)
target_compile_definitions(test_app_readme PRIVATE CORNROW_EXE="$<TARGET_FILE:cornrow>" CORNROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CORNROW_EGL_EXE="$<IF:$<BOOL:${CORNROW_BUILD_EGL}>,$<TARGET_FILE_DIR:cornrow>/cornrow-egl,>")
add_dependencies(test_app_readme cornrow)
if(CORNROW_BUILD_EGL)
  add_dependencies(test_app_readme cornrow-egl)
endif()
cornrow_add_test(app/bad_input_test.cpp LABELS app LIBS cornrow_core)
target_compile_definitions(test_app_bad_input PRIVATE CORNROW_EXE="$<TARGET_FILE:cornrow>"
  CORNROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CORNROW_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CORNROW_EGL_EXE="$<IF:$<BOOL:${CORNROW_BUILD_EGL}>,$<TARGET_FILE_DIR:cornrow>/cornrow-egl,>")
add_dependencies(test_app_bad_input cornrow)
if(CORNROW_BUILD_EGL)
  add_dependencies(test_app_bad_input cornrow-egl)
endif()
# Out of core: a 1024^3 uint16 RAW file (2 GiB of temporary disk, about 2 minutes here). Built
# always; run only with -DCORNROW_LONG_TESTS=ON (then `ctest -L long`), outside the default suite.
option(CORNROW_LONG_TESTS "register the long tests (out of core) with ctest" OFF)
add_executable(test_app_out_of_core app/out_of_core_test.cpp $<TARGET_OBJECTS:cornrow_catch_main>)
target_link_libraries(test_app_out_of_core PRIVATE cornrow_core nlohmann_json::nlohmann_json cornrow_test_support Catch2::Catch2)
target_compile_definitions(test_app_out_of_core PRIVATE CORNROW_EXE="$<TARGET_FILE:cornrow>")
add_dependencies(test_app_out_of_core cornrow)
if(CORNROW_LONG_TESTS)
  catch_discover_tests(test_app_out_of_core TEST_PREFIX "app/out_of_core: " PROPERTIES LABELS "app-long" RUN_SERIAL TRUE TIMEOUT 1200)
endif()
cornrow_add_test(app/golden_test.cpp LABELS app LIBS cornrow_core)
target_compile_definitions(test_app_golden PRIVATE CORNROW_EXE="$<TARGET_FILE:cornrow>"
  CORNROW_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_dependencies(test_app_golden cornrow)
if(CORNROW_BUILD_EGL)
  add_dependencies(test_app_cli cornrow-egl)
endif()

# The README's measurement scripts as written: minutes each, so slow and alone.
add_test(NAME "app/readme: the Performance section's scripts run as written"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/readme_scripts_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("app/readme: the Performance section's scripts run as written" PROPERTIES
                     LABELS "app-slow" RUN_SERIAL TRUE TIMEOUT 2400)

# The desktop viewer under Xvfb (installed by the test command), when it is built: its GL-free
# parts without a display, the Viewer class driven without an event loop, and the executable
# driven by keys.
if(TARGET cornrow-view)
  cornrow_add_test(app/viewer_model_test.cpp LABELS unit LIBS cornrow_viewer)
  cornrow_add_test(app/label_pick_test.cpp LABELS unit LIBS cornrow_viewer)
  add_executable(test_app_viewer app/viewer_test.cpp $<TARGET_OBJECTS:cornrow_catch_main>)
  target_link_libraries(test_app_viewer PRIVATE cornrow_viewer cornrow_test_support Catch2::Catch2)
  target_compile_definitions(test_app_viewer PRIVATE CORNROW_EXE="$<TARGET_FILE:cornrow>")
  add_dependencies(test_app_viewer cornrow)
  # One X server for the whole executable: its cases share nothing but the display.
  add_test(NAME "app/viewer: the Viewer class under Xvfb (drop, editor, files, render command)"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/xvfb_run.sh $<TARGET_FILE:test_app_viewer>)
  set_tests_properties("app/viewer: the Viewer class under Xvfb (drop, editor, files, render command)" PROPERTIES
                       LABELS "app;viewer" SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME "app/viewer: modes, screenshots and Esc under Xvfb"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/xvfb_run.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer_test.sh
                   $<TARGET_FILE:cornrow-view>)
  set_tests_properties("app/viewer: modes, screenshots and Esc under Xvfb" PROPERTIES LABELS "app;viewer"
                       SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME "app/readme: every viewer command of the README opens, draws and closes"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/xvfb_run.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/app/readme_viewer_test.sh
                   ${CMAKE_SOURCE_DIR}/README.md $<TARGET_FILE_DIR:cornrow-view>)
  set_tests_properties("app/readme: every viewer command of the README opens, draws and closes" PROPERTIES
                       LABELS "app;viewer" SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()

# The rooms' build check: no GL header in a GL-free library, and the model's rooms in one direction.
cornrow_add_test(design/rooms_test.cpp LABELS unit)
target_compile_definitions(test_design_rooms PRIVATE CORNROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
