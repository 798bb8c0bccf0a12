// locosim — reference-axle detection (see reference_axle_detector.h).
#include "control/reference_axle_detector.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace locosim {

ReferenceAxleDetector ReferenceAxleDetector::parse(const std::string& text) {
  if (text == "fastest") return ReferenceAxleDetector(Rule::Fastest);
  if (text == "mean") return ReferenceAxleDetector(Rule::Mean);
  if (text.rfind("fixed:", 0) == 0) {
    std::vector<int> axles;
    std::stringstream list(text.substr(6));
    std::string item;
    while (std::getline(list, item, ',')) {
      std::size_t used = 0;
      int axle = 0;
      try {
        axle = std::stoi(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size() || item.empty() || axle < 1)
        throw std::invalid_argument("'" + text + "': expected fixed:N with axle numbers N ≥ 1, e.g. fixed:1 or fixed:1,4");
      axles.push_back(axle);
    }
    if (axles.empty()) throw std::invalid_argument("'" + text + "': expected fixed:N, e.g. fixed:1");
    return ReferenceAxleDetector(Rule::Fixed, axles);
  }
  throw std::invalid_argument("'" + text + "': expected fastest, mean or fixed:N");
}

ReferenceAxleDetector::Choice ReferenceAxleDetector::choose(const std::vector<int>& axles, const double* creep,
                                                            int group) const {
  Choice choice;
  switch (rule_) {
    case Rule::Fastest: {
      int best = axles.front();
      for (int a : axles)
        if (creep[a] > creep[best]) best = a;
      choice = {best + 1, creep[best]};
      break;
    }
    case Rule::Mean: {
      double sum = 0.0;
      for (int a : axles) sum += creep[a];
      choice = {0, sum / static_cast<double>(axles.size())};
      break;
    }
    case Rule::Fixed: {
      const int axle = fixed_.size() == 1 ? fixed_[0] : fixed_.at(group);
      if (std::find(axles.begin(), axles.end(), axle - 1) == axles.end())
        throw std::invalid_argument("fixed reference axle " + std::to_string(axle) + " is not in controller group " +
                                    std::to_string(group + 1));
      choice = {axle, creep[axle - 1]};
      break;
    }
  }
  return choice;
}

}  // namespace locosim
