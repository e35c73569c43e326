#include "bodyfollow/stats/questionnaire_analysis.hpp"

#include <algorithm>
#include <map>

namespace bodyfollow::stats {

namespace {

ConditionSummary summarise(const std::string& condition,
                           const std::vector<const QuestionnaireResponse*>& rows,
                           const LikertScale& scale) {
  ConditionSummary s;
  s.condition = condition;
  s.participants = rows.size();
  std::vector<double> raw, weighted;
  std::vector<int> use, learn, conf, pref;
  for (const QuestionnaireResponse* r : rows) {
    raw.push_back(r->raw_tlx());
    weighted.push_back(r->weighted_tlx());
    use.push_back(r->ease_of_use);
    learn.push_back(r->ease_of_learning);
    conf.push_back(r->confidence);
    pref.push_back(r->preference);
  }
  s.raw_tlx = describe_sample(raw);
  s.weighted_tlx = describe_sample(weighted);
  s.ease_of_use = summarise_likert(use, scale);
  s.ease_of_learning = summarise_likert(learn, scale);
  s.confidence = summarise_likert(conf, scale);
  s.preference = summarise_likert(pref, scale);
  return s;
}

}  // namespace

QuestionnaireAnalysis analyse_questionnaire(const std::vector<QuestionnaireResponse>& responses,
                                            const LikertScale& scale, const std::string& first,
                                            const std::string& second) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const QuestionnaireResponse*>> by_condition;
  for (const QuestionnaireResponse& r : responses) {
    auto& rows = by_condition[r.condition];
    if (rows.empty()) order.push_back(r.condition);
    rows.push_back(&r);
  }
  QuestionnaireAnalysis a;
  for (const std::string& c : order) a.conditions.push_back(summarise(c, by_condition[c], scale));

  if (!by_condition.contains(first) || !by_condition.contains(second)) return a;
  // The reader rejects a repeated (participant, condition), so each map has one row each.
  std::map<std::string, const QuestionnaireResponse*> a_rows, b_rows;
  for (const QuestionnaireResponse* r : by_condition[first]) a_rows[r->participant] = r;
  for (const QuestionnaireResponse* r : by_condition[second]) b_rows[r->participant] = r;
  PairedTlxComparison c;
  c.first = first;
  c.second = second;
  std::vector<double> wa, wb, ra, rb;
  for (const auto& [id, row] : a_rows) {
    const auto other = b_rows.find(id);
    if (other == b_rows.end()) {
      c.unmatched.push_back(id);
      continue;
    }
    c.participants.push_back(id);
    wa.push_back(row->weighted_tlx());
    wb.push_back(other->second->weighted_tlx());
    ra.push_back(row->raw_tlx());
    rb.push_back(other->second->raw_tlx());
  }
  for (const auto& [id, row] : b_rows)
    if (!a_rows.contains(id)) c.unmatched.push_back(id);
  std::sort(c.unmatched.begin(), c.unmatched.end());
  if (c.participants.size() < 2) return a;
  c.weighted_tlx = compare_paired(wa, wb);
  c.raw_tlx = compare_paired(ra, rb);
  a.comparison = std::move(c);
  return a;
}

}  // namespace bodyfollow::stats
