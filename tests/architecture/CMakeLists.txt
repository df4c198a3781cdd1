# Layering rules of docs/architecture.md, checked on the sources themselves
# (no compilation): scripts/check-architecture.py reads the #include lines of
# hal/, controller/, experiment/, sim-hal/, runtime/linux-board/, protocol/ and
# firmware/ and the clock/entropy calls of the deterministic layers. It runs on the host
# in every preset, the cross build included (python3 is a host program, so
# ctest never hands it to the emulator).
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)

set(_check ${PROJECT_SOURCE_DIR}/scripts/check-architecture.py)

add_test(NAME unit.architecture.include_rules
         COMMAND ${Python3_EXECUTABLE} ${_check} --root ${PROJECT_SOURCE_DIR})

# The checker itself: on a tree of deliberate violations it must report exactly
# the lines marked `// violation`, so the rule above cannot pass by finding
# nothing.
add_test(NAME unit.architecture.checker_self_test
         COMMAND ${Python3_EXECUTABLE} ${_check} --expect-marked
                 --root ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/violations)

set_tests_properties(unit.architecture.include_rules unit.architecture.checker_self_test
                     PROPERTIES LABELS unit TIMEOUT 60)
