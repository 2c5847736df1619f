#pragma once
/// The style and the script every review page carries inline (foon/present/review_page.h):
/// the page is one file, and needs no network but for YouTube's player.

namespace foon::annotate::detail {

extern const char* const review_page_style;
extern const char* const review_page_script;

}  // namespace foon::annotate::detail
