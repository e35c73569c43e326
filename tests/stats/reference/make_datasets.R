# Writes the fixed golden datasets of tests/stats/data/. Run once from the repository root:
#   Rscript tests/stats/reference/make_datasets.R
# The CSVs are committed; the tests and make_reference.R read those files, so re-running this
# script is never needed (values are rounded so the CSV text is exact).
set.seed(20261214)
out <- "tests/stats/data"

# Two independent groups with similar spread (the F-test keeps Student's t-test).
eq <- data.frame(condition = rep(c("baseline", "coupled"), each = 12),
                 value = round(c(rnorm(12, 95, 14), rnorm(12, 78, 12)), 2))
write.csv(eq, file.path(out, "groups_equal_variance.csv"), row.names = FALSE, quote = FALSE)

# Unequal spread and sizes (the F-test rejects, Welch's t-test is used).
uneq <- data.frame(condition = c(rep("baseline", 12), rep("coupled", 10)),
                   value = round(c(rnorm(12, 120, 30), rnorm(10, 96, 7)), 2))
write.csv(uneq, file.path(out, "groups_unequal_variance.csv"), row.names = FALSE, quote = FALSE)

# Within-subject: each participant's time with both interfaces.
base <- rnorm(12, 100, 18)
paired <- data.frame(participant = sprintf("P%02d", 1:12),
                     baseline = round(base, 2),
                     coupled = round(base - rnorm(12, 12, 9), 2))
write.csv(paired, file.path(out, "paired_times.csv"), row.names = FALSE, quote = FALSE)

# Published example: Student (1908) / Cushny and Peebles (1905), R's datasets::sleep; extra
# hours of sleep of 10 patients under two drugs.
sl <- datasets::sleep
sleep_wide <- data.frame(patient = as.integer(sl$ID[sl$group == 1]),
                         drug1 = sl$extra[sl$group == 1], drug2 = sl$extra[sl$group == 2])
write.csv(sleep_wide, file.path(out, "sleep_student1908.csv"), row.names = FALSE, quote = FALSE)

# Mixed-model data shaped like Phase II: 12 participants x 4 cleaning trials, coupled-usage
# share in [0, 1], task time with a participant effect, a trial (learning) effect and noise.
np <- 12; nt <- 4
participant <- rep(sprintf("P%02d", 1:np), each = nt)
trial <- rep(1:nt, times = np)
share <- round(pmin(1, pmax(0, rnorm(np * nt, 0.55, 0.2))), 3)
u <- rep(rnorm(np, 0, 25), each = nt)
time <- round(420 - 130 * share - 9 * trial + u + rnorm(np * nt, 0, 30), 1)
tlx <- round(pmin(100, pmax(0, 62 - 20 * share + u / 3 + rnorm(np * nt, 0, 8))), 2)
mixed <- data.frame(participant, trial, coupled_share = share, task_time = time, tlx)
write.csv(mixed, file.path(out, "cleaning_mixed.csv"), row.names = FALSE, quote = FALSE)

# Published example: lme4's sleepstudy (Belenky et al. 2003), reaction time over days of
# sleep deprivation, 18 subjects x 10 days.
ss <- lme4::sleepstudy
write.csv(data.frame(subject = as.character(ss$Subject), days = ss$Days, reaction = ss$Reaction),
          file.path(out, "sleepstudy_belenky2003.csv"), row.names = FALSE, quote = FALSE)

# A questionnaire in the documented layout (docs/statistics.md): 12 participants x 2
# conditions, TLX ratings in steps of 5 on 0..100, five-point Likert items; no w_* columns,
# so the paper's weights apply.
q <- expand.grid(condition = c("baseline", "coupled"), participant = sprintf("P%02d", 1:12),
                 stringsAsFactors = FALSE)[, c("participant", "condition")]
rate <- function(m) pmin(100, pmax(0, 5 * round(rnorm(nrow(q), m, 18) / 5)))
shift <- ifelse(q$condition == "coupled", -10, 0)
q$mental <- rate(60 + shift); q$physical <- rate(35 + shift); q$temporal <- rate(40)
q$performance <- rate(30 + shift); q$effort <- rate(55 + shift); q$frustration <- rate(35 + shift)
likert <- function(m) pmin(5, pmax(1, round(rnorm(nrow(q), m, 0.9))))
q$ease_of_use <- likert(3.4 - shift / 20); q$ease_of_learning <- likert(3.8 - shift / 20)
q$confidence <- likert(3.5 - shift / 20); q$preference <- likert(3.2 - shift / 20)
write.csv(q, file.path(out, "questionnaire_example.csv"), row.names = FALSE, quote = FALSE)
