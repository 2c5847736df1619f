# What the tests and the fuzzers check the library against: object and unit keys as
# strings, written from the object models' definitions (string_keys.h).
add_library(foon_reference STATIC string_keys.cc)
target_link_libraries(foon_reference PUBLIC foon)
