# The README's two commands: `make demo` and `make test`.
CARGO ?= cargo

.PHONY: demo test deps deps-cgal bench fixtures fuzz clean

deps:
	@scripts/ensure-deps.sh

deps-cgal:
	@scripts/ensure-deps.sh --cgal

demo: deps
	$(CARGO) run --release --quiet -- demo

# Property tests draw from a fixed seed: a run is reproducible, and a failure
# names inputs anyone can replay. PROPTEST_RNG_SEED=<n> picks another seed,
# PROPTEST_RNG_SEED=random a fresh one (proptest warns and draws at random).
PROPTEST_RNG_SEED ?= 20261215

test: deps
	PROPTEST_RNG_SEED=$(PROPTEST_RNG_SEED) $(CARGO) test --release

# Every input path fuzzed for SECONDS seconds in all (tests/fuzz.rs), from a
# fresh seed (printed; SADR_FUZZ_SEED=<n> replays one). `make test` runs a
# fixed 200 cases per target.
SECONDS ?= 600
fuzz: deps
	SADR_FUZZ_SECONDS=$(SECONDS) $(CARGO) test --release --test fuzz -- --nocapture

bench: deps
	$(CARGO) bench --bench delaunay

# Regenerates the committed CGAL fixtures (needs libcgal-dev).
fixtures: deps-cgal
	SADR_REGENERATE_FIXTURES=1 $(CARGO) test --release --test cgal_fixtures -- --nocapture

clean:
	$(CARGO) clean
