$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  <data_dir>/<participant>/participant.yaml - optional per-participant overrides (validated by
  vtukit.core.config.load_participant; unknown keys are errors).
type: object
additionalProperties: false
properties:
  participant:
    description: the participant's id (informative; the folder name is the id)
    type: string
  fps:
    description: the participant's frame rate (replaces the study's fps)
    type: number
    exclusiveMinimum: 0
  hsv:
    description: the marker threshold, OpenCV HSV scale (H 0-180, S and V 0-255); replaces the study's bounds
    type: object
    additionalProperties: false
    properties:
      low: {type: array, items: {type: integer, minimum: 0, maximum: 255}, minItems: 3, maxItems: 3}
      high: {type: array, items: {type: integer, minimum: 0, maximum: 255}, minItems: 3, maxItems: 3}
