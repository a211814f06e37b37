# The default physics model without its momentum correction: what bench_bare_bullet builds (a bare Bullet
# loop has no correction), so scripts/bench.sh can check that both give the same trajectory bit for bit and
# measure what the correction costs.
snake:
  physics:
    momentum_correction: false
