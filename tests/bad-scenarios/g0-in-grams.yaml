# Bad: standard gravity written `1 g`: `g` is the gram, so this is a mass where an acceleration belongs.
name: g0-in-grams
vehicle: includes/config-a.yaml
propulsion: includes/case-i.yaml
earth: { g0: 1 g }
phases:
  - name: powered
    guidance: vertical
    until: [ burnout ]
