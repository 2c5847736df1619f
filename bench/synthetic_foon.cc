#include "synthetic_foon.h"

#include <random>

namespace foon::bench {

namespace {

// Kitchen words, most common first (labels are drawn Zipf-like from each list).
const std::vector<std::string> ingredients = {
    "salt",      "water",   "onion",         "garlic",       "butter",     "olive oil", "black pepper", "sugar",
    "egg",       "flour",   "milk",          "tomato",       "cheese",     "potato",    "lemon",        "chicken",
    "rice",      "carrot",  "beef",          "sweet potato", "celery",     "parsley",   "cream",        "vinegar",
    "honey",     "basil",   "ginger",        "bell pepper",  "cucumber",   "mushroom",  "spinach",      "bacon",
    "shrimp",    "lettuce", "corn",          "bread",        "pasta",      "yogurt",    "cinnamon",     "paprika",
    "cumin",     "oregano", "thyme",         "soy sauce",    "mayonnaise", "mustard",   "ketchup",      "lime",
    "apple",     "banana",  "strawberry",    "orange",       "avocado",    "zucchini",  "cabbage",      "broccoli",
    "peas",      "beans",   "lentils",       "tofu",         "pork",       "sausage",   "salmon",       "tuna",
    "chocolate", "vanilla", "baking powder", "baking soda",  "yeast",      "oats"};
const std::vector<std::string> containers = {"bowl",
                                             "pot",
                                             "frying pan",
                                             "cutting board",
                                             "plate",
                                             "baking tray",
                                             "mixing bowl",
                                             "cup",
                                             "measuring cup",
                                             "blender",
                                             "saucepan",
                                             "glass",
                                             "jar",
                                             "tray",
                                             "casserole dish",
                                             "colander",
                                             "wok",
                                             "food processor",
                                             "measuring spoon",
                                             "baking dish"};
const std::vector<std::string> tools = {"knife",  "spoon",  "spatula",  "whisk",  "tong",
                                        "fork",   "peeler", "grater",   "ladle",  "rolling pin",
                                        "masher", "brush",  "scissors", "zester", "skewer"};
const std::vector<std::string> states = {
    "whole",   "raw",    "chopped", "sliced", "diced",    "minced",  "peeled",  "cooked",  "fried",    "boiled",
    "mixed",   "melted", "ground",  "liquid", "grated",   "mashed",  "baked",   "roasted", "steamed",  "beaten",
    "whipped", "cut",    "halved",  "cubed",  "shredded", "crushed", "toasted", "grilled", "hot",      "cold",
    "frozen",  "soft",   "dry",     "wet",    "seasoned", "drained", "rinsed",  "washed",  "squeezed", "cracked"};
const std::vector<std::string> motions = {
    "pick-and-place", "pour", "stir",  "mix",    "slice", "chop",  "sprinkle", "dice",  "cut",     "fry",
    "boil",           "peel", "grate", "whisk",  "bake",  "mince", "spread",   "scoop", "squeeze", "mash",
    "roll",           "flip", "crack", "season", "blend", "drain", "rinse",    "grill", "toast",   "knead"};

}  // namespace

std::vector<SyntheticVideo> synthetic_videos(std::size_t units, unsigned seed) {
  std::mt19937 random(seed);
  // Labels are drawn with Zipf-like weights (the k-th of a list 1/k as often as the
  // first), as in the public data, where a few labels (bowl, knife, salt) are everywhere
  // and most are rare.
  auto pick = [&](const std::vector<std::string>& from) -> const std::string& {
    std::vector<double> weights;
    for (std::size_t k = 1; k <= from.size(); ++k) weights.push_back(1.0 / static_cast<double>(k));
    return from[std::discrete_distribution<std::size_t>(weights.begin(), weights.end())(random)];
  };
  auto percent = [&](int chance) { return std::uniform_int_distribution<int>(0, 99)(random) < chance; };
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
    std::string food, container, state;  // what the previous unit made
    for (std::size_t u = 0; u < per_video && made < units; ++u, ++made) {
      // Common steps recur across videos, as "slice the onion" does in the public data.
      if (!recent.empty() && percent(5)) {
        video.text += recent[std::uniform_int_distribution<std::size_t>(0, recent.size() - 1)(random)];
        food.clear();
        continue;
      }
      // A recipe's steps build on each other: most take the object the step before made,
      // so intermediate objects are shared and task trees are many units deep.
      if (food.empty() || !percent(60)) {
        food = variant(pick(ingredients));
        container = pick(containers);
        state = pick(states);
      }
      const std::string after = pick(states);
      std::string t = "O\t" + food + "\t1\nS\t" + state + "\nS\tin\t[" + container + "]\n";
      const std::size_t extra = std::uniform_int_distribution<std::size_t>(0, 3)(random);
      for (std::size_t e = 0; e < extra; ++e) t += "O\t" + pick(tools) + "\t0\n";
      t += "O\t" + container + "\t0\nS\tcontains\t{" + food + "," + pick(ingredients) + "}\n";
      t += "M\t" + pick(motions) + "\t<0:" + std::to_string(10 + u) + ",0:" + std::to_string(30 + u) + ">\n";
      t += "O\t" + food + "\t1\nS\t" + after + "\nS\tin\t[" + container + "]\n//\n";
      if (recent.size() < 1000) recent.push_back(t);
      video.text += t;
      state = after;
    }
    videos.push_back(std::move(video));
  }
  return videos;
}

}  // namespace foon::bench
