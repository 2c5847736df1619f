# What the tools show people: escaping and safe links for HTML pages, and Graphviz run as a
# program to draw them. The tools' own library, not installed: a program using libfoon
# draws with whatever it likes.
add_library(foon_present STATIC html.cc graphviz.cc)
target_link_libraries(foon_present PUBLIC foon)
