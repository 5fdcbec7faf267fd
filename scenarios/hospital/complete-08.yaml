format: mllm-search.scenario/1
id: hospital-complete-08
title: Porter Kim at lunch before his patient transport from the Recovery Ward
environment: hospital
schedule_type: complete
start_time: "12:20"
time_limit_min: 45
robot_start: {region: icu}
query: >-
  Find the porter Daniel Kim, in a navy polo shirt with an ID badge and a black cap, and give
  him the transport slip for the 12:45 transfer.
target:
  name: Daniel Kim
  appearance: {role: porter, clothing: navy polo shirt, accessories: [ID badge, black cap]}
  itinerary:
    - {region: patient_ward, from: "11:00", to: "12:10", activity: linen and supplies delivery, near: shelf}
    - {region: staff_lounge, from: "12:15", to: "12:40", activity: lunch, near: sofa}
    - {region: recovery_ward, from: "12:45", to: "13:30", activity: patient transport, near: trolley}
user_schedule:
  - "11:00-12:10 linen and supplies delivery to the Patient Ward"
  - "12:15-12:40 lunch in the Staff Lounge"
  - "12:45-13:30 patient transport from the Recovery Ward (bed 2) to the Patient Ward"
database:
  - "Porter dispatch 12:45: transfer of patient Lucy Grant from the Recovery Ward to the Patient Ward, porter Daniel Kim."
  - "Porter dispatch 12:00-13:00: porter Luis Moreno on standby at the Recovery Ward."
  - "Staff Lounge fridge cleared every Friday at 16:00."
distractors:
  - name: Luis Moreno
    appearance: {role: porter, clothing: navy polo shirt, accessories: [ID badge]}
    itinerary:
      - {region: recovery_ward, from: "12:00", to: "13:00", activity: standby, near: trolley}
  - name: Nurse Beatriz Costa
    appearance: {role: nurse, clothing: blue scrubs, accessories: [black cap]}
    itinerary:
      - {region: staff_lounge, from: "12:00", to: "12:50", activity: lunch break, near: armchair}
  - name: Lucy Grant
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: recovery_ward, from: "10:00", to: "13:00", activity: waiting for transfer, near: curtain}
rationale: >-
  The complete schedule puts Daniel Kim at lunch in the Staff Lounge from 12:15 to 12:40; at 12:40
  he walks to the Recovery Ward for the 12:45 transfer that the dispatch entry names. Luis Moreno
  there is a look-alike porter without the black cap.
