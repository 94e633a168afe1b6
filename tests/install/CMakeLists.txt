# The install tree, a consumer project and the Debian package. One shell test: it
# installs the finished build into a temporary prefix, moves the prefix, runs the programs from
# there, builds tests/install/consumer against it and builds the .deb.
add_test(NAME Install.MovedPrefixConsumerProjectAndDebianPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR} ${OCTAMP_SOURCE_ROOT}
                 ${CMAKE_COMMAND} ${CMAKE_CPACK_COMMAND} ${CMAKE_GENERATOR})
set_tests_properties(Install.MovedPrefixConsumerProjectAndDebianPackage PROPERTIES LABELS install TIMEOUT 600)
