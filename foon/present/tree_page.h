#pragma once
/// A task tree as a page (foon-retrieve --format html): the tree drawn (Graphviz's dot),
/// the steps in execution order, what the kitchen provided, what is missing or loops when
/// the tree is not executable, and for every step the videos it was seen in (a FOON read
/// from JSON or a pack keeps every unit's sources). Everything from the FOON is escaped.

#include <string>

#include "foon/query/report.h"

namespace foon::retrieve {

/// review_pages: where the videos' review pages are (make review's folder, relative to the
/// page, ending in '/'), so that each source links to its step there, and from there to
/// the video at that moment; empty: sources are named, not linked.
std::string tree_page(const search::Problem& problem, const Answer& answer, const std::string& review_pages);

}  // namespace foon::retrieve
