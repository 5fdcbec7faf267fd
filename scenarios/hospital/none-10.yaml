format: mllm-search.scenario/1
id: hospital-none-10
title: A child recovering from a tonsillectomy before her transfer to a patient room
environment: hospital
schedule_type: none
start_time: "10:45"
time_limit_min: 45
robot_start: {region: exam_rooms}
query: >-
  Find the young patient Mia Johnson, a girl in pink pajamas with a teddy bear and a wristband,
  and bring her the colouring book her grandmother dropped off at reception.
target:
  name: Mia Johnson
  appearance: {role: patient, clothing: pink pajamas, accessories: [teddy bear, wristband]}
  itinerary:
    - {region: operating_room, from: "08:30", to: "09:30", activity: tonsillectomy, near: stretcher}
    - {region: recovery_ward, from: "09:38", to: "11:45", activity: recovering in bay 2, near: curtain}
    - {region: patient_rooms_west, from: "11:52", to: "14:00", activity: resting in bed 1, near: bed}
database:
  - "EHR Mia Johnson (8 years): tonsillectomy 08:30-09:30; then Recovery Ward, bay 2; transfer to Patient Rooms (West), bed 1, planned for 11:45 if stable."
  - "Patient Rooms (West) bed 1: cleaning and bed preparation 10:30-11:30."
  - "Visitor log 09:40: Mrs. Karen Johnson (mother of Mia Johnson) to the Recovery Ward."
  - "Patient Rooms (West) bed 3: Lily Chen (7 years), admitted for observation."
distractors:
  - name: Lily Chen
    appearance: {role: patient, clothing: pink pajamas, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_west, from: "08:00", to: "15:00", activity: observation in bed 3, near: bed}
  - name: Mrs. Karen Johnson
    appearance: {role: visitor, clothing: green cardigan, accessories: [handbag]}
    itinerary:
      - {region: recovery_ward, from: "09:40", to: "11:45", activity: sitting with her daughter, near: curtain}
  - name: Nurse Ali Rahimi
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: recovery_ward, from: "07:00", to: "15:00", activity: recovery nurse, near: trolley}
  - name: Cleaner Mehmet Aydin
    appearance: {role: cleaner, clothing: grey uniform, accessories: [yellow gloves]}
    itinerary:
      - {region: patient_rooms_west, from: "10:30", to: "11:30", activity: preparing bed 1, near: bed}
rationale: >-
  No schedule. The EHR says Mia is in the Recovery Ward (bay 2) after her tonsillectomy until the
  transfer planned for 11:45, and her bed in Patient Rooms (West) is still being prepared: the
  Recovery Ward is most likely, Patient Rooms (West) second, the Operating Room third (surgery
  over). Lily Chen in Patient Rooms (West) is a look-alike girl in pink pajamas without a teddy
  bear.
