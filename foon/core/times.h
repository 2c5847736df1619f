#pragma once
/// Reading a motion's time fields as a start and an end. The files write them in several
/// forms: two fields ("0:12" "0:41", "Assumed" "Assumed"), or one ("<0:12,0:41>",
/// "<0:12-0:41>", "<Assumed>"); a time is m:ss, mm:ss, h:mm:ss (each with an optional
/// .fff) or a number of seconds.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foon {

/// "m:ss", "mm:ss", "h:mm:ss", each with an optional ".fff", or a number of seconds; the
/// seconds, or nullopt when the text is none of these.
std::optional<double> parse_time(std::string_view text);

/// Whether a time field says the time was not seen ("Assumed", "assumed").
bool is_assumed_time(std::string_view text);

/// A motion's start and end, as written and in seconds.
struct Times {
  std::optional<std::string> start, end;  ///< as written; none: assumed, or no time written
  std::optional<double> start_s, end_s;   ///< none: assumed, or not a time
  /// The fields are a start and an end (or none, or assumed) that read as times, the end
  /// not before the start; otherwise (two ranges, "4:21:50" beside "4:24") start and end
  /// are left out.
  bool valid = true;
};

/// The start and end of time fields in any of their forms.
Times times_of(const std::vector<std::string>& fields);

}  // namespace foon
