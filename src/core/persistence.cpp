// Persistence of the Rips 2-skeleton over Z/2 (ALGORITHMS.md sections 3.2-3.4).
//
// Why the optimised path gives the plain path's pairs. The pairing of a filtration (a total order
// of simplices) is unique: any reduction of the boundary matrix that only adds columns to later
// columns yields the same pivots. Reducing the coboundary matrix instead - columns = edges from
// youngest to oldest, pivot of a column = its oldest triangle - is the standard reduction of the
// anti-transposed boundary matrix, and its pivot pairs are exactly the homology pairs (pairing
// duality, de Silva, Morozov and Vejdemo-Johansson, "Dualities in persistent (co)homology", 2011).
// Three shortcuts do not change the result:
// - clearing: a forest edge is paired with a vertex in degree 0, so its degree-1 column reduces
//   to zero and is skipped (Chen and Kerber, "Persistent homology computation with a twist");
// - apparent pairs: if t is the oldest triangle of e and e the youngest edge of t, (e, t) is a
//   pair of every reduction (Bauer, "Ripser", 2021, section 3.5). With triangles ordered by
//   (longest edge, apex), this is the triangle with longest edge e and the smallest apex;
// - emergent pairs: a column whose pivot is nobody's pivot yet is reduced.
// The apparent columns are final from the start, so reducing every column by them alone (phase
// 1 below, in parallel) performs exactly the additions the standard reduction would perform
// first; phase 2 then continues each column in the standard order with all stored columns.
// Negative edges never have a triangle with them as longest edge (the two other edges are older
// and already connect the endpoints), so every such triangle belongs to a positive edge.
#include <holes3d/core/persistence.h>

#include "parallel_for.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d {

namespace {

constexpr Point_id no_apex = std::numeric_limits<Point_id>::max();

class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n), rank_(n, 0)
  {
    std::iota(parent_.begin(), parent_.end(), Point_id(0));
  }
  Point_id find(Point_id x)
  {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]]; // path halving
      x = parent_[x];
    }
    return x;
  }
  /// Joins the sets of a and b; false if they were one set already.
  bool unite(Point_id a, Point_id b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
      return false;
    if (rank_[a] < rank_[b])
      std::swap(a, b);
    parent_[b] = a;
    rank_[a] += (rank_[a] == rank_[b]);
    return true;
  }

private:
  std::vector<Point_id> parent_;
  std::vector<std::uint8_t> rank_;
};

/// Section 3.2: union-find in filtration order. Returns 1 for positive edges, 0 for forest edges.
std::vector<char> classify_edges(const Rips_complex_2& complex, Persistence& result)
{
  const std::vector<Rips_edge>& edges = complex.edges();
  std::vector<char> positive(edges.size(), 0);
  Union_find components(complex.number_of_vertices());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (components.unite(edges[e].u, edges[e].v))
      result.forest_edges.push_back(static_cast<Edge_id>(e));
    else
      positive[e] = 1;
  }
  result.betti_0 = complex.number_of_vertices() - result.forest_edges.size();
  return positive;
}

// ------------------------------------------------------------------ plain (thesis) reduction

void reduce_plain(const Rips_complex_2& complex, const std::vector<char>& positive,
                  Persistence& result)
{
  const std::vector<Rips_triangle> triangles = complex.triangles_in_filtration_order();
  // stored[i]: the cycle lambda^i kept at T[i]; empty while edge i is unpaired.
  std::vector<std::vector<Edge_id>> stored(complex.number_of_edges());
  std::vector<Edge_id> lambda, sum;
  for (const Rips_triangle& t : triangles) {
    lambda.clear();
    for (Edge_id e : t.edges)
      if (positive[e])
        lambda.push_back(e);
    std::sort(lambda.begin(), lambda.end());
    while (!lambda.empty()) {
      const Edge_id i = lambda.back();
      if (stored[i].empty()) {
        stored[i] = lambda;
        result.pairs.push_back(Persistence_pair{i, t.key});
        break;
      }
      sum.clear();
      std::set_symmetric_difference(lambda.begin(), lambda.end(), stored[i].begin(),
                                    stored[i].end(), std::back_inserter(sum));
      lambda.swap(sum);
    }
  }
  std::sort(result.pairs.begin(), result.pairs.end(),
            [](const Persistence_pair& a, const Persistence_pair& b) { return a.edge < b.edge; });
  result.number_of_triangles = triangles.size();
}

// ------------------------------------------------------------------ optimised (cohomology)

/// A triangle key as one integer with the same order: (max_edge, apex) lexicographically.
using Key = std::uint64_t;
constexpr Key no_key = std::numeric_limits<Key>::max(); // max_edge is below 2^32 - 1

Key encode(const Triangle_key& t)
{
  return (Key(t.max_edge) << 32) | t.apex;
}
Triangle_key decode(Key k)
{
  return Triangle_key{static_cast<Edge_id>(k >> 32), static_cast<Point_id>(k & 0xffffffffu)};
}

/// Pivot -> stored column, open addressing with linear probing. Only the columns that went
/// through the reduction are here; apparent pivots are recognised from the per-edge apex array.
class Pivot_table
{
public:
  explicit Pivot_table(std::size_t expected)
  {
    std::size_t capacity = 16;
    shift_ = 60;
    while (capacity < 2 * expected) {
      capacity *= 2;
      --shift_;
    }
    keys_.assign(capacity, no_key);
    values_.resize(capacity);
    mask_ = capacity - 1;
  }
  /// The column stored for pivot k, or none.
  std::uint32_t find(Key k) const
  {
    for (std::size_t slot = hash(k);; slot = (slot + 1) & mask_) {
      if (keys_[slot] == k)
        return values_[slot];
      if (keys_[slot] == no_key)
        return none;
    }
  }
  void insert(Key k, std::uint32_t value)
  {
    std::size_t slot = hash(k);
    while (keys_[slot] != no_key)
      slot = (slot + 1) & mask_;
    keys_[slot] = k;
    values_[slot] = value;
  }
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

private:
  std::size_t hash(Key k) const
  {
    // Fibonacci hashing: the high bits of the product depend on every bit of the key.
    return static_cast<std::size_t>((k * 0x9e3779b97f4a7c15ULL) >> shift_);
  }
  std::vector<Key> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0;
  unsigned shift_ = 60;
};

/// Asks for the cache line at p ahead of its use (a hint only).
void prefetch(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// Calls f(w, uw, vw) for each common neighbour w of u and v in the complex, with the ids of the
/// edges uw and vw, in increasing w order (a merge of the two sorted rows).
template <class Function>
void for_each_common_neighbor(const Rips_complex_2& complex, Point_id u, Point_id v, Function f)
{
  const Id_range<Point_id> a = complex.neighbors(u), b = complex.neighbors(v);
  const Id_range<Edge_id> a_edge = complex.incident_edges(u), b_edge = complex.incident_edges(v);
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const Point_id x = a[i], y = b[j];
    if (x == y)
      f(x, a_edge[i], b_edge[j]);
    // Branch-free advance: the order of x and y is unpredictable.
    i += (x <= y);
    j += (y <= x);
  }
}

/// The coboundary of edge e, sorted. Like Rips_complex_2::for_each_coface, but the
/// apex follows from which of the three edges is the longest, without reading the edge array:
/// that random access dominated the reduction.
void coboundary(const Rips_complex_2& complex, Edge_id e, std::vector<Key>& out)
{
  out.clear();
  const Rips_edge& edge = complex.edges()[e];
  for_each_common_neighbor(complex, edge.u, edge.v, [&](Point_id w, Edge_id uw, Edge_id vw) {
    if (e > uw && e > vw)
      out.push_back(encode(Triangle_key{e, w}));
    else if (uw > vw)
      out.push_back(encode(Triangle_key{uw, edge.v}));
    else
      out.push_back(encode(Triangle_key{vw, edge.u}));
  });
  std::sort(out.begin(), out.end());
}

/// Sorts `values` and keeps one copy of each value of odd multiplicity (a sum over Z/2).
template <class T>
void cancel_pairs(std::vector<T>& values)
{
  std::sort(values.begin(), values.end());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < values.size();) {
    std::size_t j = i + 1;
    while (j < values.size() && values[j] == values[i])
      ++j;
    if ((j - i) % 2 == 1)
      values[kept++] = values[i];
    i = j;
  }
  values.resize(kept);
}

/// The part of a column beyond its stored head: the entries greater than `threshold` of the sum
/// of the coboundaries of some edges, regenerated on demand. `source` names the edges.
struct Tail
{
  Key threshold = no_key; // no_key: nothing beyond the head
  std::uint32_t source = 0;
};

/// The working column: a Z/2 sum of sorted runs of keys, merged lazily through a heap of run
/// heads, so that only entries up to the final pivot are ever compared. A run may end in a
/// tail, which is expanded (by the `expand` callback) when the merge reaches it.
class Working_column
{
public:
  void clear()
  {
    keys_.clear();
    heads_.clear();
  }
  /// Adds the sorted run [first, last), followed by `tail`.
  void add(const Key* first, const Key* last, Tail tail = {})
  {
    if (first == last)
      return;
    const std::size_t begin = keys_.size();
    keys_.insert(keys_.end(), first, last);
    heads_.push_back(Run{keys_[begin], begin, keys_.size(), tail});
    std::push_heap(heads_.begin(), heads_.end(), later);
  }
  /// Adds a sorted column without tail that holds `pivot`, the key just popped: the two copies
  /// cancel.
  void add_owner(const std::vector<Key>& column, Key pivot)
  {
    if (!column.empty() && column.front() == pivot) {
      add(column.data() + 1, column.data() + column.size());
    } else {
      add(column.data(), column.data() + column.size());
      add(&pivot, &pivot + 1);
    }
  }
  /// Removes and returns the oldest key of odd multiplicity, or no_key if the column is zero.
  /// expand(tail) must add the tail's entries; they are all larger than the current key.
  template <class Expand>
  Key pop_pivot(Expand expand)
  {
    while (!heads_.empty()) {
      const Key k = heads_.front().key;
      std::size_t multiplicity = 0;
      while (!heads_.empty() && heads_.front().key == k) {
        const Tail tail = advance_front();
        if (tail.threshold != no_key)
          expand(tail);
        ++multiplicity;
      }
      if (multiplicity % 2 == 1)
        return k;
    }
    return no_key;
  }
  /// After the pivot was popped: moves up to `max` more keys of odd multiplicity into `head`
  /// without expanding any tail, and returns the threshold up to which `head` is complete.
  Key take_head(std::size_t max, std::vector<Key>& head)
  {
    for (std::size_t taken = 0; taken < max && !heads_.empty();) {
      const Key k = heads_.front().key;
      std::size_t multiplicity = 0;
      bool truncated = false;
      while (!heads_.empty() && heads_.front().key == k) {
        truncated = advance_front().threshold != no_key || truncated;
        ++multiplicity;
      }
      if (multiplicity % 2 == 1) {
        head.push_back(k);
        ++taken;
      }
      if (truncated)
        return k; // the tail's entries are larger than k
    }
    return heads_.empty() ? no_key : head.back();
  }

private:
  struct Run
  {
    Key key; // keys_[next]
    std::size_t next, end;
    Tail tail;
  };
  static bool later(const Run& a, const Run& b) { return a.key > b.key; }
  /// Advances the front run; returns its tail if the run just ended.
  Tail advance_front()
  {
    std::pop_heap(heads_.begin(), heads_.end(), later);
    Run& run = heads_.back();
    if (++run.next == run.end) {
      const Tail tail = run.tail;
      heads_.pop_back();
      return tail;
    }
    run.key = keys_[run.next];
    std::push_heap(heads_.begin(), heads_.end(), later);
    return Tail{};
  }
  std::vector<Key> keys_;
  std::vector<Run> heads_;
};

/// Apparent pairs and the triangle count in one pass: every triangle is found once, from its
/// longest edge (a positive edge, see the top of the file); the smallest apex there is the
/// edge's apparent partner. Returns the triangle count; apex[e] stays no_apex if e is not the
/// longest edge of any triangle.
std::size_t find_apparent_pairs(const Rips_complex_2& complex, Execution execution,
                                std::vector<Point_id>& apex)
{
  const std::size_t n = complex.number_of_vertices();
  apex.assign(complex.number_of_edges(), no_apex);
  // A few large blocks: each owns a vertex-indexed scratch array.
  constexpr std::size_t blocks = 16;
  const std::size_t block_size = (n + blocks - 1) / blocks;
  std::vector<std::size_t> block_triangles(blocks, 0);
  internal::parallel_for(blocks, execution, [&](std::size_t b) {
    // edge_to[w] = the edge uw while vertex u is processed. Marking u's row once and scanning
    // each row v is cheaper than merging rows u and v for every edge uv.
    constexpr Edge_id unmarked = std::numeric_limits<Edge_id>::max();
    std::vector<Edge_id> edge_to(n, unmarked);
    std::size_t count = 0;
    for (std::size_t u = b * block_size; u < std::min(n, (b + 1) * block_size); ++u) {
      const Id_range<Point_id> row = complex.neighbors(static_cast<Point_id>(u));
      const Id_range<Edge_id> row_edges = complex.incident_edges(static_cast<Point_id>(u));
      for (std::size_t k = 0; k < row.size(); ++k)
        edge_to[row[k]] = row_edges[k];
      for (std::size_t k = 0; k < row.size(); ++k) {
        const Point_id v = row[k];
        if (v < u)
          continue; // edge uv is handled from its smaller endpoint: disjoint slots
        const Edge_id e = row_edges[k];
        const Id_range<Point_id> v_row = complex.neighbors(v);
        const Id_range<Edge_id> v_row_edges = complex.incident_edges(v);
        Point_id first = no_apex; // apex[e] is a cache miss away: write it once
        for (std::size_t j = 0; j < v_row.size(); ++j) {
          // w = v_row[j] closes a triangle with longest edge e iff uw and vw are older than e
          // (an unmarked w is not a neighbour of u).
          if (edge_to[v_row[j]] < e && v_row_edges[j] < e) {
            if (first == no_apex)
              first = v_row[j]; // rows are sorted: the first apex is the smallest
            ++count;
          }
        }
        if (first != no_apex)
          apex[e] = first;
      }
      for (Point_id w : row)
        edge_to[w] = unmarked;
    }
    block_triangles[b] = count;
  });
  return std::accumulate(block_triangles.begin(), block_triangles.end(), std::size_t(0));
}

/// How many entries of each reduced column are stored; the rest is regenerated when needed.
constexpr std::size_t head_length = 8;

/// Phase 1's result for a block of consecutive columns: each column reduced by the apparent
/// columns, as its head (pivot first; empty for a zero column), the threshold up to which the
/// head is complete, and the apparent edges added.
struct Partial_block
{
  std::vector<Key> heads;
  std::vector<std::size_t> heads_end;
  std::vector<Key> thresholds;
  std::vector<Edge_id> terms;
  std::vector<std::size_t> terms_end;
};

/// Reduces the coboundary of e by apparent columns only, which are final before the reduction
/// starts: while the pivot is an apparent pair's triangle, add that edge's coboundary.
void reduce_by_apparent_columns(const Rips_complex_2& complex,
                                const std::vector<Point_id>& apparent_apex, Edge_id e,
                                Working_column& working, std::vector<Key>& cofaces,
                                Partial_block& out)
{
  coboundary(complex, e, cofaces);
  working.clear();
  working.add(cofaces.data(), cofaces.data() + cofaces.size());
  Key threshold = no_key;
  const auto no_tails = [](Tail) {};
  for (Key pivot = working.pop_pivot(no_tails); pivot != no_key;
       pivot = working.pop_pivot(no_tails)) {
    const Triangle_key t = decode(pivot);
    if (apparent_apex[t.max_edge] != t.apex) {
      out.heads.push_back(pivot);
      threshold = working.take_head(head_length - 1, out.heads);
      break;
    }
    out.terms.push_back(t.max_edge);
    coboundary(complex, t.max_edge, cofaces);
    working.add_owner(cofaces, pivot);
  }
  out.heads_end.push_back(out.heads.size());
  out.thresholds.push_back(threshold);
  out.terms_end.push_back(out.terms.size());
}

void reduce_optimised(const Rips_complex_2& complex, const std::vector<char>& positive,
                      Execution execution, Persistence& result)
{
  const std::size_t m = complex.number_of_edges();
  std::vector<Point_id> apparent_apex;
  result.number_of_triangles = find_apparent_pairs(complex, execution, apparent_apex);

  std::vector<Edge_id> columns; // the columns to reduce, youngest first
  for (std::size_t e = m; e-- > 0;)
    if (positive[e] && apparent_apex[e] == no_apex)
      columns.push_back(static_cast<Edge_id>(e));

  // Phase 1, parallel: every column reduced by the apparent columns. Most columns end at a
  // pivot nobody else claims, and phase 2 only has to look that up.
  constexpr std::size_t block_size = 1024;
  std::vector<Partial_block> blocks((columns.size() + block_size - 1) / block_size);
  internal::parallel_for(blocks.size(), execution, [&](std::size_t b) {
    Working_column working;
    std::vector<Key> cofaces;
    for (std::size_t i = b * block_size; i < std::min(columns.size(), (b + 1) * block_size); ++i)
      reduce_by_apparent_columns(complex, apparent_apex, columns[i], working, cofaces, blocks[b]);
  });

  // Phase 2, sequential in column order: the standard reduction. A reduced column R is stored
  // as its first head_length entries and its terms, the edges whose coboundaries sum to R
  // (Ripser's reduction matrix). Adding it reads the head; the rest is regenerated from the
  // terms only if the reduction gets that far, which is rare. Storing R entirely took 250 MB
  // on a 1M-point plane; regenerating it on every addition, three times the time.
  Pivot_table pivots(columns.size());
  std::vector<Key> heads, thresholds;
  std::vector<std::size_t> heads_end;
  std::vector<Edge_id> terms;
  std::vector<std::size_t> terms_end;
  std::vector<Persistence_pair> reduced_pairs; // youngest edge first
  const auto head_of = [&](std::size_t c) {
    return std::make_pair(heads.data() + (c == 0 ? 0 : heads_end[c - 1]),
                          heads.data() + heads_end[c]);
  };
  const auto terms_of = [&](std::size_t c) {
    return std::make_pair(terms.data() + (c == 0 ? 0 : terms_end[c - 1]),
                          terms.data() + terms_end[c]);
  };

  std::vector<Key> cofaces, head;
  std::vector<Edge_id> v_working;     // the terms of the working column, with repetitions
  std::vector<Edge_id> current_terms; // the terms of phase 1's column
  Working_column working;
  constexpr std::uint32_t current_column = std::numeric_limits<std::uint32_t>::max();
  // Adds the entries beyond `threshold` of the coboundaries of edges[first, last).
  const auto add_coboundaries = [&](const Edge_id* first, const Edge_id* last, Key threshold) {
    for (const Edge_id* e = first; e != last; ++e) {
      // The rows are cache misses: request them all before the merges need them.
      const Rips_edge& edge = complex.edges()[*e];
      prefetch(complex.neighbors(edge.u).begin());
      prefetch(complex.incident_edges(edge.u).begin());
      prefetch(complex.neighbors(edge.v).begin());
      prefetch(complex.incident_edges(edge.v).begin());
    }
    for (const Edge_id* e = first; e != last; ++e) {
      coboundary(complex, *e, cofaces);
      const Key* first_key = cofaces.data();
      const Key* last_key = first_key + cofaces.size();
      working.add(std::upper_bound(first_key, last_key, threshold), last_key);
    }
  };
  const auto expand = [&](Tail tail) {
    if (tail.source == current_column) {
      add_coboundaries(current_terms.data(), current_terms.data() + current_terms.size(),
                       tail.threshold);
    } else {
      const auto [first, last] = terms_of(tail.source);
      add_coboundaries(first, last, tail.threshold);
    }
  };
  const auto store = [&](Edge_id e, const Key* head_first, const Key* head_last, Key threshold) {
    const Key pivot = *head_first;
    pivots.insert(pivot, static_cast<std::uint32_t>(heads_end.size()));
    heads.insert(heads.end(), head_first, head_last);
    heads_end.push_back(heads.size());
    thresholds.push_back(threshold);
    cancel_pairs(v_working);
    terms.push_back(e);
    terms.insert(terms.end(), v_working.begin(), v_working.end());
    terms_end.push_back(terms.size());
    reduced_pairs.push_back(Persistence_pair{e, decode(pivot)});
  };

  for (std::size_t i = 0; i < columns.size(); ++i) {
    const Edge_id e = columns[i];
    const std::size_t k = i % block_size;
    if (k == 0 && i > 0)
      blocks[i / block_size - 1] = Partial_block(); // copied into the stores: release it
    const Partial_block& block = blocks[i / block_size];
    const Key* head_first = block.heads.data() + (k == 0 ? 0 : block.heads_end[k - 1]);
    const Key* head_last = block.heads.data() + block.heads_end[k];
    if (head_first == head_last)
      continue; // zero column: e is essential
    const Edge_id* terms_first = block.terms.data() + (k == 0 ? 0 : block.terms_end[k - 1]);
    const Edge_id* terms_last = block.terms.data() + block.terms_end[k];
    v_working.assign(terms_first, terms_last);
    if (pivots.find(*head_first) == Pivot_table::none) {
      store(e, head_first, head_last, block.thresholds[k]);
      continue;
    }
    // Phase 1's column, then every owner of its pivot in turn.
    current_terms.assign(1, e);
    current_terms.insert(current_terms.end(), terms_first, terms_last);
    working.clear();
    working.add(head_first, head_last, Tail{block.thresholds[k], current_column});
    for (Key pivot = working.pop_pivot(expand); pivot != no_key;
         pivot = working.pop_pivot(expand)) {
      const Triangle_key t = decode(pivot);
      if (apparent_apex[t.max_edge] == t.apex) {
        v_working.push_back(t.max_edge);
        coboundary(complex, t.max_edge, cofaces);
        working.add_owner(cofaces, pivot);
        continue;
      }
      const std::uint32_t owner = pivots.find(pivot);
      if (owner == Pivot_table::none) {
        head.assign(1, pivot);
        const Key threshold = working.take_head(head_length - 1, head);
        store(e, head.data(), head.data() + head.size(), threshold);
        break;
      }
      const auto [owner_first, owner_last] = terms_of(owner);
      v_working.insert(v_working.end(), owner_first, owner_last);
      const auto [owner_head_first, owner_head_last] = head_of(owner);
      working.add(owner_head_first, owner_head_last, Tail{thresholds[owner], owner});
      working.add(&pivot, &pivot + 1); // cancels the owner's copy of the pivot
    }
    // A column reduced to zero: e is essential.
  }

  // Apparent and reduced pairs, merged by edge.
  result.pairs.reserve(m - result.forest_edges.size());
  auto reduced = reduced_pairs.rbegin();
  for (std::size_t e = 0; e < m; ++e) {
    if (apparent_apex[e] != no_apex)
      result.pairs.push_back(Persistence_pair{
          static_cast<Edge_id>(e), Triangle_key{static_cast<Edge_id>(e), apparent_apex[e]}});
    else if (reduced != reduced_pairs.rend() && reduced->edge == e)
      result.pairs.push_back(*reduced++);
  }
}

} // namespace

Persistence compute_persistence(const Rips_complex_2& complex, Reduction reduction,
                                Execution execution)
{
  Persistence result;
  const std::vector<char> positive = classify_edges(complex, result);
  switch (reduction) {
  case Reduction::plain:
    reduce_plain(complex, positive, result);
    break;
  case Reduction::optimised:
    reduce_optimised(complex, positive, execution, result);
    break;
  default:
    throw std::invalid_argument("compute_persistence: unknown reduction " +
                                std::to_string(static_cast<int>(reduction)));
  }
  // Pairs are sorted by edge: the unpaired positive edges fall out of one merge.
  auto pair = result.pairs.begin();
  for (std::size_t e = 0; e < positive.size(); ++e) {
    if (!positive[e])
      continue;
    if (pair != result.pairs.end() && pair->edge == e)
      ++pair;
    else
      result.essential_edges.push_back(static_cast<Edge_id>(e));
  }
  result.betti_1 = result.essential_edges.size();
  result.positive_triangles = result.number_of_triangles - result.pairs.size();
  return result;
}

} // namespace holes3d
