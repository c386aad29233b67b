"""toposafe in a notebook, as a script: simulate a fleet, fit a safety region on its topological
features, explain it with rules, and plot it.

    python examples/python/quickstart.py [OUT_DIR]

(CI runs it with a small experiment; raise RUNS / STEPS for the paper's sizes: 10,000 x 2000.)
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import toposafe  # noqa: E402

RUNS, STEPS = 600, 600
out = Path(sys.argv[1] if len(sys.argv) > 1 else "quickstart-out")
out.mkdir(parents=True, exist_ok=True)

# 1. Simulate: the paper's collision experiment (Cross scenario, 20 Thymios running HL).
runs = toposafe.simulate("collision", runs=RUNS, steps=STEPS)
runs.to_csv(out / "runs.csv", index=False)
print(f"{len(runs)} runs, {int((runs.collisions > 0).sum())} with a collision")

# 2. Features and label: the entropy statistics; +1 = safe (no collision).
features = ["mean_entropy", "median_entropy", "std_entropy", "iqr_entropy"]
y = np.where(runs.collisions == 0, 1, -1)
rng = np.random.default_rng(0)
part = rng.permutation(len(runs))
train, calib, test = part[: len(part) * 2 // 5], part[len(part) // 2:], part[len(part) * 2 // 5: len(part) // 2]
X = runs[features]

# 3. A safety region: the adjustable SVM, calibrated by conformal prediction at epsilon = 0.1.
svm = toposafe.AdjustableSVM(sigma=0.5, eta=0.3, tau=0.5).fit(X.iloc[train], y[train])
region = toposafe.SafetyRegion(svm, method="cp", epsilon=0.1).calibrate(X.iloc[calib], y[calib])
counts = region.evaluate(X.iloc[test], y[test])
print(f"CP region: rho = {region.rho_:.4f}; on the test runs {counts}")

# 4. Explanations: global rules for collisions, a local anchor for one run near the border.
skope = toposafe.SkopeRules(n_estimators=30, random_state=12).fit(X.iloc[train], y[train] == -1)
for rule, (precision, recall, _) in skope.rules_[:3]:
    print(f"collision rule: {rule}  (precision {precision:.2f}, recall {recall:.2f})")
explainer = toposafe.AnchorsExplainer(region, X.iloc[train])
border = test[np.argmin(np.abs(region.decision_function(X.iloc[test])))]
anchor = explainer.explain(X.iloc[border], index=int(border))
print(f"run {runs.seed[border]}: {anchor}")

# 5. Plot: the runs in the (mean, std) plane, coloured by the region's decision.
inside = region.predict(X) == 1
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.scatter(runs.mean_entropy[inside], runs.std_entropy[inside], s=6, c="tab:green", label="inside the region")
ax.scatter(runs.mean_entropy[~inside], runs.std_entropy[~inside], s=6, c="tab:grey", label="outside")
bad = y == -1
ax.scatter(runs.mean_entropy[bad], runs.std_entropy[bad], s=18, facecolors="none", edgecolors="tab:red", label="collision")
ax.set_xlabel("mean persistent entropy (nats)")
ax.set_ylabel("std of persistent entropy (nats)")
ax.set_title(f"CP safety region, epsilon 0.1 ({RUNS} runs)")
ax.legend(loc="best", fontsize=8)
fig.tight_layout()
fig.savefig(out / "region.png", dpi=120)
print(f"figure: {out / 'region.png'}")
