# The README's two commands: `make demo` and `make test`.
CARGO ?= cargo

.PHONY: demo test deps deps-cgal bench fixtures clean

deps:
	@scripts/ensure-deps.sh

deps-cgal:
	@scripts/ensure-deps.sh --cgal

demo: deps
	$(CARGO) run --release --quiet -- demo

test: deps
	$(CARGO) test --release

bench: deps
	$(CARGO) bench --bench delaunay

# Regenerates the committed CGAL fixtures (needs libcgal-dev).
fixtures: deps-cgal
	SADR_REGENERATE_FIXTURES=1 $(CARGO) test --release --test cgal_fixtures -- --nocapture

clean:
	$(CARGO) clean
