# Tests in tiers (docs/testing.md):
#   cpu    — pure CPU: reference, materials, presets, meshes, camera maths, images
#   gl     — headless GL (EGL or OSMesa, SHADELAB_GL_BACKEND): every variant compiles, GPU against the
#            reference, goldens, the backends against each other
#   window — the explorer under Xvfb (tests/window/*.sh)
#   stress — numerical stability
#
# The folders mirror the targets they test: model/ (shadelab_model), gl/ (shadelab_gl), backends/
# (the headless contexts), instruments/ (shadelab_teaching), app/ (the explorer's logic and
# app/common), window/ and instruments_window/ (the real windows), cli/ (every binary's command line);
# stress/ and fuzz/ are tiers of their own. support/ holds the helpers the suites share.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)

# --- model: scene, reference, materials, camera, presets, images, meshes, textures (cpu tier) ---
add_executable(shadelab_model_tests
    model/test_scene.cpp
    model/test_lighting_models.cpp
    model/test_microfacet.cpp
    model/test_reference.cpp
    model/test_materials.cpp
    model/test_camera.cpp
    model/test_preset.cpp
    model/test_preset_obj_check.cpp
    model/test_preset_objects.cpp
    model/test_preset_maps.cpp
    model/test_image.cpp
    model/test_file_writer.cpp
    model/test_srgb.cpp
    model/test_validity.cpp
    model/test_number_text.cpp
    model/test_mesh.cpp
    model/test_texture.cpp
    model/test_scene_link.cpp
)
target_link_libraries(shadelab_model_tests PRIVATE shadelab_model GTest::gtest_main shadelab_warnings)
# test_texture.cpp writes a JPEG with stb_image_write; test_preset.cpp reads JSON itself to check that
# saving keeps every value.
target_link_libraries(shadelab_model_tests PRIVATE shadelab::stb nlohmann_json::nlohmann_json)
target_compile_definitions(shadelab_model_tests PRIVATE
    SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(shadelab_model_tests PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)

# --- gl: the GL objects, textures, variants, the GPU against the reference, the wireframe ---
add_executable(shadelab_gl_tests
    gl/test_gl_objects.cpp
    gl/test_gl_texture.cpp
    gl/test_gl_texture_reference.cpp
    gl/test_gl_variants.cpp
    gl/test_gl_model_files.cpp
    gl/test_gl_microfacet.cpp
    gl/test_gl_reference.cpp
    gl/test_gl_wireframe.cpp
)
target_link_libraries(shadelab_gl_tests PRIVATE shadelab_gl shadelab_teaching shadelab_headless shadelab_shaders
                                                GTest::gtest_main shadelab_warnings)
target_include_directories(shadelab_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/gl/src)
target_compile_definitions(shadelab_gl_tests PRIVATE
    SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(shadelab_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)

# The headless backends: names, SHADELAB_GL_BACKEND, each backend's context, EGL's device platform,
# and every example rendered on EGL and on OSMesa in one process (skipped where a backend is missing).
add_executable(shadelab_backend_tests backends/test_gl_backends.cpp)
target_link_libraries(shadelab_backend_tests PRIVATE shadelab_gl shadelab_teaching shadelab_headless GTest::gtest_main shadelab_warnings)
target_include_directories(shadelab_backend_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/gl/src)
target_compile_definitions(shadelab_backend_tests PRIVATE SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                          $<$<BOOL:${SHADELAB_HAVE_EGL}>:SHADELAB_TEST_HAVE_EGL=1>)
gtest_discover_tests(shadelab_backend_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)

# --- stress tier ---
# CPU: 10^6 reference evaluations, and a child process SIGKILLed while it saves presets.
add_executable(shadelab_stress_tests
    stress/test_stress_reference.cpp
    stress/test_save_kill.cpp
)
target_link_libraries(shadelab_stress_tests PRIVATE shadelab_model shadelab_teaching GTest::gtest_main shadelab_warnings)
# One at a time: each SaveKill test's child keeps a core busy writing, and a second one beside it
# slows the first enough that fewer of its kills land inside a write than the test asks for.
gtest_discover_tests(shadelab_stress_tests PROPERTIES LABELS stress RESOURCE_LOCK shadelab_stress_cpu
                     DISCOVERY_TIMEOUT 60)
# GPU: >= 10^3 small renders of random and adversarial scenes through every pipeline, the
# float-vs-double table, bad OBJ files through the Renderer.
add_executable(shadelab_stress_gpu_tests
    stress/test_stress_gpu.cpp
    stress/test_float_vs_double.cpp
    stress/test_bad_obj_render.cpp
    stress/test_stress_microfacet.cpp
)
target_link_libraries(shadelab_stress_gpu_tests PRIVATE shadelab_gl shadelab_teaching shadelab_headless shadelab_shaders
                                                        GTest::gtest_main shadelab_warnings)
target_include_directories(shadelab_stress_gpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/gl/src)
target_compile_definitions(shadelab_stress_gpu_tests PRIVATE SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_STRESS_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/stress/regressions")
gtest_discover_tests(shadelab_stress_gpu_tests PROPERTIES LABELS stress TIMEOUT 600 DISCOVERY_TIMEOUT 60)
# Every input the preset fuzzer ever found (tests/fuzz/corpus_regressions/) replayed through
# parsePreset: the cpu tier, so it runs without clang or libFuzzer.
add_executable(shadelab_fuzz_regression_tests fuzz/test_fuzz_regressions.cpp)
target_link_libraries(shadelab_fuzz_regression_tests PRIVATE shadelab_model shadelab_teaching GTest::gtest_main shadelab_warnings)
target_compile_definitions(shadelab_fuzz_regression_tests PRIVATE
    SHADELAB_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_regressions"
    SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(shadelab_fuzz_regression_tests PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)

# --- app (explorer) ---
# Unit tests of the explorer's logic without a UI (cpu tier), and the real explorer under Xvfb driven
# by xdotool (window tier, tests/window/run_window_tests.sh; skipped with code 77 where Xvfb or xdotool
# is missing).
if(TARGET shadelab_app_logic)
    add_executable(shadelab_app_tests
        app/test_app_slider_mappings.cpp
        app/test_app_document.cpp
        app/test_app_camera_control.cpp
        app/test_app_shortcuts.cpp
        app/test_app_example_files.cpp
        app/test_app_edit_history.cpp
        app/test_app_objects.cpp
        app/test_app_data_dir.cpp
        app/test_app_compare.cpp
        app/test_app_difference_map.cpp
        app/test_app_term_views.cpp
        app/test_app_shader_watch.cpp
        app/test_app_overlay_geometry.cpp
        app/test_app_instrument_host.cpp
        app/test_app_object_pick.cpp
        app/test_app_texture_slots.cpp
        app/test_app_copy_link.cpp
        app/test_app_start_modes.cpp
    )
    target_link_libraries(shadelab_app_tests PRIVATE shadelab_app_logic shadelab_instruments shadelab_model shadelab_teaching GTest::gtest_main shadelab_warnings)
    target_compile_definitions(shadelab_app_tests PRIVATE SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
    # Named "app.<Suite>.<Test>" (run them with: ctest -R "^app[.]"), in the cpu tier.
    gtest_discover_tests(shadelab_app_tests TEST_PREFIX "app." PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)

    # Checks the window tests' screenshots (reads PNGs with shadelab::readPng).
    add_executable(shadelab_screenshot_check window/screenshot_check.cpp)
    target_link_libraries(shadelab_screenshot_check PRIVATE shadelab_model shadelab_teaching shadelab_warnings)

    # window.startup, window.controls; window.explorer-instruments,
    # window.explorer-instrument-input, window.explorer-live-shaders (the instruments inside
    # the explorer; window.instruments is the instruments' own demo window, below);
    # window.explorer-presentation (Tab, the UI scale and F11); window.explorer-hall (the light theme,
    # animations from the explorer, the remembered window and instruments); window.explorer-objects
    # (click to select, the outline, the glyphs on every object); window.explorer-texture-slots (the
    # panel's texture slots); window.explorer-links (File > Copy link, and a link opened);
    # window.explorer-start-modes (--lecture-step and --challenge, as the web page's ?lecture= and ?challenge=).
    foreach(window_test IN ITEMS startup controls instruments instrument-input live-shaders presentation wysiwyg hall objects
                                 texture-slots links start-modes)
        set(test_name window.${window_test})
        if(window_test MATCHES "^(instruments|instrument-input|live-shaders|presentation|wysiwyg|hall|objects|texture-slots|links|start-modes)$")
            set(test_name window.explorer-${window_test})
        endif()
        add_test(NAME ${test_name}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/run_window_tests.sh ${window_test}
                         $<TARGET_FILE:shadelab> $<TARGET_FILE:shadelab_screenshot_check>
                         ${CMAKE_CURRENT_SOURCE_DIR}/window/data)
        set_tests_properties(${test_name} PROPERTIES LABELS window SKIP_RETURN_CODE 77 TIMEOUT 300)
    endforeach()
endif()
# --- end app (explorer) ---

# --- animation job: shadelab-render --animate and the explorer's Animate window (gl tier) ---
add_executable(shadelab_animation_job_gl_tests app/test_gl_animation_job.cpp)
target_link_libraries(shadelab_animation_job_gl_tests PRIVATE shadelab_animation_job shadelab_headless GTest::gtest_main
                                                              shadelab_warnings)
gtest_discover_tests(shadelab_animation_job_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
# --- end animation job ---

# --- instruments ---
# The teaching instruments' core logic: probe numbers against the reference, plot samples,
# GLSL/C++ export, lecture sequence, challenge score, animations, the false-colour views, contact
# sheets (sweep parsing, layout and labels; they need the label font from fonts-dejavu-core). cpu tier.
#
# "Copy as C++" is tested by compiling its output: shadelab_code_export_generator writes exportCpp()
# of an awkward scene and of these presets into exported_scenes.cpp, compiled into the test below.
set(SHADELAB_CODE_EXPORT_PRESETS
    gold-sphere.json spot-on-plane.json attenuation-falloff.json obj-nonuniform-scale.json red-plastic.json
    chrome-torus.json)
list(TRANSFORM SHADELAB_CODE_EXPORT_PRESETS PREPEND ${PROJECT_SOURCE_DIR}/examples/ OUTPUT_VARIABLE
     SHADELAB_CODE_EXPORT_PRESET_FILES)
add_executable(shadelab_code_export_generator instruments/code_export/generate_exported_scenes.cpp)
target_link_libraries(shadelab_code_export_generator PRIVATE shadelab_model shadelab_teaching shadelab_warnings)
add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/exported_scenes.cpp
    COMMAND shadelab_code_export_generator ${CMAKE_CURRENT_BINARY_DIR}/exported_scenes.cpp
            ${PROJECT_SOURCE_DIR}/examples ${SHADELAB_CODE_EXPORT_PRESETS}
    DEPENDS shadelab_code_export_generator ${SHADELAB_CODE_EXPORT_PRESET_FILES}
    COMMENT "Exporting example scenes as C++ (exportCpp) to compile them into the tests"
    VERBATIM)

add_executable(shadelab_instrument_tests
    instruments/test_probe.cpp
    instruments/test_probe_texture.cpp
    instruments/test_lobe.cpp
    instruments/test_code_export.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/exported_scenes.cpp
    instruments/test_lecture.cpp
    instruments/test_challenge.cpp
    instruments/test_animation.cpp
    instruments/test_false_color.cpp
    instruments/test_false_color_maps.cpp
    instruments/test_contact_sheet.cpp
    instruments/test_link_loader.cpp
)
target_include_directories(shadelab_instrument_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/instruments)
target_link_libraries(shadelab_instrument_tests PRIVATE shadelab_model shadelab_teaching GTest::gtest_main shadelab_warnings)
target_compile_definitions(shadelab_instrument_tests PRIVATE SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(shadelab_instrument_tests PROPERTIES LABELS cpu DISCOVERY_TIMEOUT 60)
# gl tier: "copy as GLSL" compiles on the headless backend and its uniform initialisers hold the scene's values; the
# built-in challenges score 100 against their own render and less from the starting scene; every cell of
# a contact sheet against single renders, in-process and through shadelab-render; the false-colour views
# against the GPU's debug outputs, and `shadelab-render --view` against the view computed in-process.
add_executable(shadelab_instrument_gl_tests
    instruments/test_code_export_gl.cpp
    instruments/test_challenge_gl.cpp
    instruments/test_gl_contact_sheet.cpp
    instruments/test_gl_false_color.cpp
    instruments/test_gl_scene_link.cpp
)
target_link_libraries(shadelab_instrument_gl_tests PRIVATE shadelab_gl shadelab_teaching shadelab_headless GTest::gtest_main shadelab_warnings)
target_include_directories(shadelab_instrument_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/gl/src)
target_compile_definitions(shadelab_instrument_gl_tests PRIVATE SHADELAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                               SHADELAB_RENDER_EXE="$<TARGET_FILE:shadelab-render>")
add_dependencies(shadelab_instrument_gl_tests shadelab-render)
gtest_discover_tests(shadelab_instrument_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
# window tier: every instrument in a real window under Xvfb (shadelab-instruments-demo), checked from
# its screenshots; skipped (77) where Xvfb, xdotool or ImageMagick is missing.
if(TARGET shadelab-instruments-demo)
    add_executable(shadelab_instruments_screenshot_probe instruments_window/screenshot_probe.cpp)
    target_link_libraries(shadelab_instruments_screenshot_probe PRIVATE shadelab_model shadelab_teaching shadelab_warnings)
    add_test(NAME window.instruments
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/instruments_window/instruments_window_test.sh
                     $<TARGET_FILE:shadelab-instruments-demo> $<TARGET_FILE:shadelab_instruments_screenshot_probe>
                     ${PROJECT_SOURCE_DIR}/examples)
    set_tests_properties(window.instruments PROPERTIES LABELS window SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# --- end instruments ---

# --- perf behaviour ---
# What the renderer skips, checked by behaviour, never by time (gl tier).
add_executable(shadelab_gl_perf_tests
    gl/test_gl_perf_behaviour.cpp
)
target_link_libraries(shadelab_gl_perf_tests PRIVATE shadelab_gl shadelab_teaching shadelab_headless shadelab_shaders
                                                     GTest::gtest_main shadelab_warnings)
target_include_directories(shadelab_gl_perf_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/gl/src)
gtest_discover_tests(shadelab_gl_perf_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
# --- end perf behaviour ---

# --- false-colour term views ---
# instruments/test_false_color.cpp (cpu) and instruments/test_gl_false_color.cpp (gl) are in the
# instruments' binaries above. The explorer's keys, light choice and light names for the views (cpu tier, with the other app tests).
if(TARGET shadelab_app_tests)
    target_sources(shadelab_app_tests PRIVATE app/test_app_false_color_views.cpp)
endif()
# window.explorer-false-color: each view opened with the explorer's --view and checked in the window's
# screenshot by the mean colours of regions of the sphere (shadelab_false_color_check), plus the keys.
if(TARGET shadelab_screenshot_check)
    add_executable(shadelab_false_color_check window/false_color_check.cpp)
    target_link_libraries(shadelab_false_color_check PRIVATE shadelab_model shadelab_teaching shadelab_warnings)
    add_test(NAME window.explorer-false-color
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/run_window_tests.sh false-color
                     $<TARGET_FILE:shadelab> $<TARGET_FILE:shadelab_screenshot_check> ${CMAKE_CURRENT_SOURCE_DIR}/window/data)
    set_tests_properties(window.explorer-false-color PROPERTIES LABELS window SKIP_RETURN_CODE 77 TIMEOUT 300
                         ENVIRONMENT "SHADELAB_FALSE_COLOR_CHECK=$<TARGET_FILE:shadelab_false_color_check>")
endif()
# --- end false-colour term views ---

# window.explorer-document: what the explorer does with the user's files: a preset with a garbage OBJ
# and a read-only example, opened and saved from the window (tests/window/document_mode.sh).
if(TARGET shadelab_screenshot_check)
    add_test(NAME window.explorer-document
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/run_window_tests.sh document
                     $<TARGET_FILE:shadelab> $<TARGET_FILE:shadelab_screenshot_check> ${CMAKE_CURRENT_SOURCE_DIR}/window/data)
    set_tests_properties(window.explorer-document PROPERTIES LABELS window SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# Command-line conventions of every binary and shadelab-render's outputs (stdout, FIFO, /dev/full,
# formats by extension, checks before the work); gl tier, since it renders.
find_program(SHADELAB_CONVERT convert)
if(SHADELAB_CONVERT)
    set(_cli_explorer -)
    set(_cli_bench -)
    set(_cli_demo -)
    if(TARGET shadelab)
        set(_cli_explorer $<TARGET_FILE:shadelab>)
    endif()
    if(TARGET shadelab-bench)
        set(_cli_bench $<TARGET_FILE:shadelab-bench>)
    endif()
    if(TARGET shadelab-instruments-demo)
        set(_cli_demo $<TARGET_FILE:shadelab-instruments-demo>)
    endif()
    add_test(NAME cli.conventions
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_conventions_test.sh $<TARGET_FILE:shadelab-render>
                     ${_cli_explorer} ${_cli_bench} ${_cli_demo} ${PROJECT_SOURCE_DIR}/examples)
    set_tests_properties(cli.conventions PROPERTIES LABELS gl TIMEOUT 300)
endif()

# --- layering: the rooms' one-way dependencies are enforced by the include paths ---
# Each of these sources includes a header of a higher room from a target that links only the model;
# the test builds it and passes only when the compiler reports that header as not found.
foreach(_check gl:renderer instruments:probe)
    string(REPLACE ":" ";" _parts ${_check})
    list(GET _parts 0 _room)
    list(GET _parts 1 _header)
    add_executable(shadelab_layering_${_room} EXCLUDE_FROM_ALL layering/model_cannot_include_${_room}.cpp)
    target_link_libraries(shadelab_layering_${_room} PRIVATE shadelab_model)
    add_test(NAME layering.model_cannot_include_${_room}
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target shadelab_layering_${_room})
    set_tests_properties(layering.model_cannot_include_${_room} PROPERTIES
        LABELS cpu
        PASS_REGULAR_EXPRESSION "shadelab/${_header}\\.h: No such file|'shadelab/${_header}\\.h' file not found")
endforeach()

# The example textures are the output of their script (python3, standard library only).
find_program(SHADELAB_PYTHON3 python3)
if(SHADELAB_PYTHON3)
    add_test(NAME example_textures.reproducible
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_example_textures.sh ${PROJECT_SOURCE_DIR}/examples/textures)
    set_tests_properties(example_textures.reproducible PROPERTIES LABELS cpu TIMEOUT 120)
    # docs/web.md's list of the lecture's steps, the challenges and the examples is the start page's
    # (app/web/start_list.py, the list's one home); the message names the command that updates it.
    add_test(NAME docs.web_start_list
             COMMAND ${SHADELAB_PYTHON3} ${PROJECT_SOURCE_DIR}/app/web/start_list.py ${PROJECT_SOURCE_DIR}/examples
                     --check-doc ${PROJECT_SOURCE_DIR}/docs/web.md)
    set_tests_properties(docs.web_start_list PROPERTIES LABELS cpu TIMEOUT 60)
endif()
