# What the tests and the fuzzers share: object and unit keys as strings, written from the
# object models' definitions (string_keys.h), the library's reference; and forged packs
# (pack_forgery.h).
add_library(foon_test_support STATIC string_keys.cc pack_forgery.cc)
target_link_libraries(foon_test_support PUBLIC foon)
