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
  audio_offset:
    description: >-
      per take id, the time (s) in the take's audio file at which frame 0 was captured
      (positive: the audio starts before frame 0; negative: after it). Takes not listed: 0
    type: object
    propertyNames: {type: string, pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"}
    additionalProperties: {type: number}
  hsv:
    description: the marker threshold, OpenCV HSV scale (H 0-180, S and V 0-255); replaces the study's bounds
    type: object
    additionalProperties: false
    properties:
      low: {type: array, items: {type: integer, minimum: 0, maximum: 255}, minItems: 3, maxItems: 3}
      high: {type: array, items: {type: integer, minimum: 0, maximum: 255}, minItems: 3, maxItems: 3}
