# The test programs that render the golden scenes (each writes test_output/<scene>.png), for
# the scripts that build only those: debug_equals_release.sh and golden_build.sh source this.
programs=(hello_texture_test photo_cube_test texture_filtering_test shading_models_test lit_texture_test
          normal_mapping_example_test lod_normal_map_test debug_views_test pbr_test file_materials_test)
