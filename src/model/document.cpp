#include "model/document.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace bs {

namespace {

// Equal input: the elements compare equal once their revisions are set alike.
template <class T>
bool same_input(const T& a, const T& b) {
  if (a.revision == b.revision) return a == b;
  T copy = a;
  copy.revision = b.revision;
  return copy == b;
}

template <class T>
bool stamp_collection(std::vector<T>& after, const std::vector<T>& before, std::uint64_t& counter) {
  if constexpr (RevisedElement<T>) {
    std::map<decltype(T::id), const T*> old;
    for (const T& x : before) old.emplace(x.id, &x);
    bool changed = after.size() != before.size();
    for (std::size_t i = 0; i < after.size(); ++i) {
      T& x = after[i];
      auto it = old.find(x.id);
      if (it == old.end() || !same_input(x, *it->second)) {
        x.revision = ++counter;
        changed = true;
      } else if (x.revision != it->second->revision) {
        x.revision = it->second->revision;  // unchanged input keeps its revision
      }
      // Order matters to the document (drawing order, file order) even when no element did.
      if (!changed && before[i].id != x.id) changed = true;
    }
    return changed;
  } else {
    return after != before;
  }
}

}  // namespace

bool Document::empty() const {
  bool any = false;
  for_each_collection(*this, [&](std::string_view, const auto& c) { any = any || !c.empty(); });
  return !any;
}

void Document::clear() {
  for_each_collection(*this, [](std::string_view, auto& c) { c.clear(); });
}

bool stamp_revisions(Document& after, const Document& before, std::uint64_t& counter) {
  bool changed = false;
  for_each_collection_pair(after, before, [&](std::string_view, auto& now, const auto& old) {
    changed = stamp_collection(now, old, counter) || changed;
  });
  // The id counters too: a counter that moved is a change even if no element did.
  std::vector<std::uint32_t> counters_after, counters_before;
  for_each_id_counter(after, [&](std::string_view, std::uint32_t n) { counters_after.push_back(n); });
  for_each_id_counter(before, [&](std::string_view, std::uint32_t n) { counters_before.push_back(n); });
  if (counters_after != counters_before) changed = true;
  after.revision = changed ? ++counter : before.revision;
  return changed;
}

void restamp_all(Document& doc, std::uint64_t& counter) {
  for_each_collection(doc, [&](std::string_view, auto& collection) {
    using T = typename std::remove_cvref_t<decltype(collection)>::value_type;
    if constexpr (RevisedElement<T>)
      for (T& x : collection) x.revision = ++counter;
  });
  doc.revision = ++counter;
}

std::uint64_t max_revision(const Document& doc) {
  std::uint64_t m = doc.revision;
  for_each_collection(doc, [&](std::string_view, const auto& collection) {
    using T = typename std::remove_cvref_t<decltype(collection)>::value_type;
    if constexpr (RevisedElement<T>)
      for (const T& x : collection) m = std::max<std::uint64_t>(m, x.revision);
  });
  return m;
}

}  // namespace bs
