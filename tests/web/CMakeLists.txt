# The viewer's tests run on node with the npm packages of web/ (scripts/setup installs node, the
# packages and Debian's chromium; a missing one is a failure, never a skip): the LOD rule against
# a brute-force projection, the server of `boundlod view`, and the page in headless chromium.
set(viewer_web_dir ${PROJECT_SOURCE_DIR}/web)
set(viewer_cli_args --cli $<TARGET_FILE:boundlod_cli> --web ${viewer_web_dir})
add_test(NAME ViewerSelection.MatchesBruteForceProjection
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/lod_select_test.mjs ${viewer_web_dir})
add_test(NAME ViewServer.ServesThePageAndTheModelOnly
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/server_test.mjs ${viewer_cli_args})
add_test(NAME ViewerBrowser.LoadsRendersAndSwitchesLevels
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.mjs ${viewer_cli_args})
add_test(NAME ViewerBrowser.APartThatVanishesDrawsNothing
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/viewer_vanish_test.mjs ${viewer_cli_args})
add_test(NAME ViewerBrowser.PixelRatioTwoDrawsTheCssPixelLevel
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/viewer_dpr_test.mjs ${viewer_cli_args})
add_test(NAME ViewerBrowser.OpensDroppedAndPickedFilesFromAnyStaticServer
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/viewer_files_test.mjs ${viewer_cli_args})
add_test(NAME ViewerBrowser.SilhouettesWithinPPlusOnePixel
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/silhouette_test.mjs ${viewer_cli_args}
                 --models ${PROJECT_SOURCE_DIR}/../shared/models)
set_tests_properties(ViewerSelection.MatchesBruteForceProjection ViewServer.ServesThePageAndTheModelOnly
                     ViewerBrowser.LoadsRendersAndSwitchesLevels ViewerBrowser.APartThatVanishesDrawsNothing
                     ViewerBrowser.PixelRatioTwoDrawsTheCssPixelLevel
                     ViewerBrowser.OpensDroppedAndPickedFilesFromAnyStaticServer
                     ViewerBrowser.SilhouettesWithinPPlusOnePixel PROPERTIES TIMEOUT 300)
