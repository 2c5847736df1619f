#include "synthetic_foon.h"

#include <random>

namespace foon::bench {

namespace {

const std::vector<std::string> ingredients = {
    "onion", "garlic", "tomato", "potato", "sweet potato", "carrot", "egg", "milk", "butter", "flour",
    "sugar", "salt", "black pepper", "olive oil", "rice", "water", "cheese", "chicken", "beef", "lemon"};
const std::vector<std::string> containers = {"bowl", "pot", "frying pan", "cutting board", "plate", "baking tray",
                                             "mixing bowl", "cup", "measuring cup", "blender"};
const std::vector<std::string> tools = {"knife", "spoon", "spatula", "whisk", "tong", "fork", "peeler", "grater"};
const std::vector<std::string> states = {"whole", "raw", "chopped", "sliced", "diced", "minced", "peeled",
                                         "cooked", "fried", "boiled", "mixed", "melted", "ground", "liquid"};
const std::vector<std::string> motions = {"slice", "chop", "dice", "pour", "mix", "stir", "fry", "boil",
                                          "pick-and-place", "sprinkle", "peel", "grate", "whisk", "bake"};

}  // namespace

std::vector<SyntheticVideo> synthetic_videos(std::size_t units, unsigned seed) {
  std::mt19937 random(seed);
  auto pick = [&](const std::vector<std::string>& from) -> const std::string& {
    return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(random)];
  };
  // Variants multiply the vocabulary as videos grow, like a corpus of many recipes.
  const std::size_t variants = 1 + units / 2000;
  auto variant = [&](const std::string& label) {
    const std::size_t v = std::uniform_int_distribution<std::size_t>(0, variants - 1)(random);
    return v == 0 ? label : label + " " + std::to_string(v);
  };
  std::vector<SyntheticVideo> videos;
  std::vector<std::string> recent;  // units that later videos repeat
  const std::size_t per_video = 20;
  for (std::size_t made = 0; made < units;) {
    SyntheticVideo video;
    video.name = "video-" + std::to_string(videos.size()) + ".txt";
    video.text = "# Source:\thttps://example.org/" + std::to_string(videos.size()) + "\n//\n";
    for (std::size_t u = 0; u < per_video && made < units; ++u, ++made) {
      // Common steps recur across videos, as "slice the onion" does in the public data.
      if (!recent.empty() && std::uniform_int_distribution<int>(0, 99)(random) < 5) {
        video.text += recent[std::uniform_int_distribution<std::size_t>(0, recent.size() - 1)(random)];
        continue;
      }
      std::string t;
      const std::string food = variant(pick(ingredients));
      const std::string container = pick(containers);
      const std::string before = pick(states);
      const std::string after = pick(states);
      t += "O\t" + food + "\t1\nS\t" + before + "\nS\tin\t[" + container + "]\n";
      const std::size_t extra = std::uniform_int_distribution<std::size_t>(0, 3)(random);
      for (std::size_t e = 0; e < extra; ++e) t += "O\t" + pick(tools) + "\t0\n";
      t += "O\t" + container + "\t0\nS\tcontains\t{" + food + "," + pick(ingredients) + "}\n";
      t += "M\t" + pick(motions) + "\t<0:" + std::to_string(10 + u) + ",0:" + std::to_string(30 + u) + ">\n";
      t += "O\t" + food + "\t1\nS\t" + after + "\nS\tin\t[" + container + "]\n//\n";
      if (recent.size() < 1000) recent.push_back(t);
      video.text += t;
    }
    videos.push_back(std::move(video));
  }
  return videos;
}

}  // namespace foon::bench
