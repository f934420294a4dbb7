# The demo the README's main command runs.
include: reach_base.yaml
