# Reference values for the golden tests of src/stats (tests/stats/*_golden_test.cpp).
# Run from the repository root (needs R with lme4 and lmerTest; Debian: r-base-core
# r-cran-lme4 r-cran-lmertest; R is NOT a build or CI dependency, the output is committed):
#   Rscript tests/stats/reference/make_reference.R
# Writes tests/stats/reference/reference_values.csv (key,value with 17 significant digits)
# and prints R's own summaries for a reader to compare by eye.
suppressPackageStartupMessages({ library(lme4); library(lmerTest) })
data_dir <- "tests/stats/data"
keys <- character(); vals <- numeric()
put <- function(key, value) {
  stopifnot(length(value) == 1, is.finite(value))
  keys <<- c(keys, key); vals <<- c(vals, unname(value))
}
put_htest <- function(prefix, h) {
  put(paste0(prefix, ".statistic"), h$statistic)
  put(paste0(prefix, ".df"), if (length(h$parameter) == 1) h$parameter else NA)
  put(paste0(prefix, ".p"), h$p.value)
  put(paste0(prefix, ".ci_low"), h$conf.int[1])
  put(paste0(prefix, ".ci_high"), h$conf.int[2])
}

# --- Two independent groups: var.test, Student's and Welch's t-test, effect sizes ---------
for (name in c("groups_equal_variance", "groups_unequal_variance")) {
  d <- read.csv(file.path(data_dir, paste0(name, ".csv")))
  x <- d$value[d$condition == "baseline"]; y <- d$value[d$condition == "coupled"]
  v <- var.test(x, y)
  print(v)
  put(paste0(name, ".f.statistic"), v$statistic)
  put(paste0(name, ".f.df_num"), v$parameter[1]); put(paste0(name, ".f.df_den"), v$parameter[2])
  put(paste0(name, ".f.p"), v$p.value)
  put(paste0(name, ".f.ci_low"), v$conf.int[1]); put(paste0(name, ".f.ci_high"), v$conf.int[2])
  for (eq in c(TRUE, FALSE)) {
    h <- t.test(x, y, var.equal = eq)
    print(h)
    prefix <- paste0(name, if (eq) ".student" else ".welch")
    put_htest(prefix, h)
    put(paste0(prefix, ".estimate"), h$estimate[1] - h$estimate[2])
    put(paste0(prefix, ".se"), h$stderr)
  }
  # Effect sizes by their textbook formulas (no package): Cohen's d with the pooled SD,
  # Hedges' g with the exact gamma-function correction J(df).
  nx <- length(x); ny <- length(y); df <- nx + ny - 2
  sp <- sqrt(((nx - 1) * var(x) + (ny - 1) * var(y)) / df)
  d_cohen <- (mean(x) - mean(y)) / sp
  J <- exp(lgamma(df / 2) - lgamma((df - 1) / 2)) / sqrt(df / 2)
  put(paste0(name, ".cohen_d"), d_cohen); put(paste0(name, ".hedges_g"), J * d_cohen)
}

# --- Paired t-tests -----------------------------------------------------------------------
pt <- read.csv(file.path(data_dir, "paired_times.csv"))
h <- t.test(pt$baseline, pt$coupled, paired = TRUE); print(h)
put_htest("paired_times", h); put("paired_times.estimate", h$estimate)
put("paired_times.dz", mean(pt$baseline - pt$coupled) / sd(pt$baseline - pt$coupled))
# Student (1908): the published t for these data is 4.06 (drug 2 minus drug 1).
sl <- read.csv(file.path(data_dir, "sleep_student1908.csv"))
h <- t.test(sl$drug2, sl$drug1, paired = TRUE); print(h)
put_htest("sleep_student1908", h); put("sleep_student1908.estimate", h$estimate)

# --- Linear mixed models, random intercept, REML and ML, Satterthwaite df (lmerTest) -------
# The profiled deviance is flat to rounding at its minimum, so any optimiser (lme4's bobyqa
# even with rhoend = 1e-12, or optimize()) stops about 3e-8 (relative) away from it in theta;
# the fixed effects and df move with theta at that order, and p-values of 1e-18 amplify it.
# So theta is polished to the root of the deviance's derivative (numDeriv's Richardson
# gradient, uniroot), and the model is then assembled by lme4 itself at that theta
# (lFormula, mkLmerDevfun, mkMerMod) and handed to lmerTest. The plain lmer() fit is kept as
# a cross-check: its fixed effects must agree to 1e-6.
ctrl <- lmerControl(optimizer = "bobyqa", optCtrl = list(rhoend = 1e-12, maxfun = 1e5))
cm <- read.csv(file.path(data_dir, "cleaning_mixed.csv"))
ss <- read.csv(file.path(data_dir, "sleepstudy_belenky2003.csv"))
ss$subject <- factor(ss$subject)
models <- list(
  cleaning_time = list(task_time ~ coupled_share + (1 | participant), cm),
  cleaning_time_trial = list(task_time ~ coupled_share + trial + (1 | participant), cm),
  cleaning_tlx = list(tlx ~ coupled_share + (1 | participant), cm),
  sleepstudy = list(reaction ~ days + (1 | subject), ss))
polished_fit <- function(formula, data, reml) {
  plain <- lmer(formula, data = data, REML = reml, control = ctrl)
  lf <- lFormula(formula, data = data, REML = reml)
  devf <- do.call(mkLmerDevfun, lf)
  th0 <- getME(plain, "theta")
  slope <- function(t) numDeriv::grad(devf, t)
  th <- uniroot(slope, th0 * c(1 - 1e-4, 1 + 1e-4), tol = 1e-14)$root
  opt <- list(par = th, fval = devf(th), conv = 0, message = "theta polished by uniroot")
  m <- mkMerMod(environment(devf), opt, lf$reTrms, fr = lf$fr)
  # The model carries no call update() could re-run, so lmerTest gets the deviance function
  # directly (its internal as_lmerModLT, what as_lmerModLmerTest calls after update()).
  polished <- lmerTest:::as_lmerModLT(m, devfun = devf, tol = 1e-8)
  stopifnot(all(abs(fixef(polished) - fixef(plain)) <= 1e-6 * abs(fixef(plain))))
  cat(sprintf("theta: lmer %.15g, polished %.15g\n", th0, th))
  polished
}
for (name in names(models)) {
  for (reml in c(TRUE, FALSE)) {
    f <- polished_fit(models[[name]][[1]], models[[name]][[2]], reml)
    prefix <- paste0(name, if (reml) ".reml" else ".ml")
    co <- summary(f, ddf = "Satterthwaite")$coefficients
    print(prefix); print(co, digits = 10)
    for (term in rownames(co)) {
      tp <- paste0(prefix, ".", term)
      put(paste0(tp, ".estimate"), co[term, "Estimate"])
      put(paste0(tp, ".se"), co[term, "Std. Error"])
      put(paste0(tp, ".df"), co[term, "df"])
      put(paste0(tp, ".t"), co[term, "t value"])
      put(paste0(tp, ".p"), co[term, "Pr(>|t|)"])
    }
    vc <- as.data.frame(VarCorr(f))
    put(paste0(prefix, ".var_group"), vc$vcov[1])
    put(paste0(prefix, ".var_residual"), vc$vcov[2])
    put(paste0(prefix, ".loglik"), as.numeric(logLik(f)))
  }
}

# --- Questionnaire: weighted NASA-TLX (paper weights) and Likert summaries -----------------
q <- read.csv(file.path(data_dir, "questionnaire_example.csv"))
w <- c(mental = 5, physical = 1, temporal = 0, performance = 3, effort = 4, frustration = 2)
q$weighted <- as.vector(as.matrix(q[, names(w)]) %*% w) / 15
q$raw <- rowMeans(q[, names(w)])
for (cond in c("baseline", "coupled")) {
  s <- q[q$condition == cond, ]
  put(paste0("questionnaire.", cond, ".weighted_tlx_mean"), mean(s$weighted))
  put(paste0("questionnaire.", cond, ".raw_tlx_mean"), mean(s$raw))
  for (item in c("ease_of_use", "ease_of_learning", "confidence", "preference")) {
    qs <- quantile(s[[item]], c(0.25, 0.5, 0.75), type = 7)
    p <- paste0("questionnaire.", cond, ".", item)
    put(paste0(p, ".median"), qs[2]); put(paste0(p, ".q1"), qs[1]); put(paste0(p, ".q3"), qs[3])
    put(paste0(p, ".mean"), mean(s[[item]])); put(paste0(p, ".sd"), sd(s[[item]]))
  }
}
# Paired comparison of the weighted TLX, as the report will run it.
b <- q[q$condition == "baseline", ]; cpl <- q[q$condition == "coupled", ]
stopifnot(all(b$participant == cpl$participant))
h <- t.test(b$weighted, cpl$weighted, paired = TRUE)
put_htest("questionnaire.weighted_tlx_paired", h)

out <- data.frame(key = keys, value = sprintf("%.17g", vals))
writeLines(c(sprintf("# Written by tests/stats/reference/make_reference.R with %s, lme4 %s, lmerTest %s",
                     R.version.string, packageVersion("lme4"), packageVersion("lmerTest")),
             "key,value", paste(out$key, out$value, sep = ",")),
           "tests/stats/reference/reference_values.csv")
cat(length(keys), "reference values written\n")
