format: mllm-search.scenario/1
id: hospital-partial-08
title: The surgeon's afternoon post-operative reviews (incomplete schedule)
environment: hospital
schedule_type: partial
start_time: "16:30"
time_limit_min: 45
robot_start: {region: patient_ward}
query: >-
  Find the surgeon Dr. Hana Sato, a woman in blue scrubs with a surgical cap and a headlamp
  pushed up on her forehead, and give her the CT images for tomorrow's first case.
target:
  name: Dr. Hana Sato
  appearance: {role: surgeon, clothing: blue scrubs, accessories: [surgical cap, headlamp]}
  itinerary:
    - {region: operating_room, from: "07:30", to: "13:30", activity: three surgeries, near: anesthesia machine}
    - {region: staff_lounge, from: "13:40", to: "14:30", activity: late lunch, near: sofa}
    - {region: doctors_offices, from: "14:35", to: "15:55", activity: operation notes, near: desk}
    - {region: recovery_ward, from: "16:00", to: "17:30", activity: post-operative reviews, near: curtain}
    - {region: doctors_offices, from: "17:35", to: "19:00", activity: paperwork, near: desk}
user_schedule:
  - "07:30-13:30 three surgeries in the Operating Room"
  - "19:00-20:00 handover to the night team in the Doctors' Offices"
database:
  - "Recovery Ward 16:00-17:30: Dr. Hana Sato reviews this morning's three operated patients (bays 1-3)."
  - "On-call list: Dr. Sato reachable through the Recovery Ward nurse until 17:30."
  - "Operating Room 15:00-18:00: emergency list, surgeon Dr. Felix Baumann."
  - "Patient Ward: bed 1 linen change at 17:00."
distractors:
  - name: Dr. Felix Baumann
    appearance: {role: surgeon, clothing: blue scrubs, accessories: [surgical cap]}
    itinerary:
      - {region: operating_room, from: "15:00", to: "18:00", activity: emergency list, near: stretcher}
  - name: Nurse Ali Rahimi
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: recovery_ward, from: "14:00", to: "18:00", activity: recovery nurse, near: trolley}
  - name: Porter Daniel Kim
    appearance: {role: porter, clothing: navy polo shirt, accessories: [ID badge, black cap]}
    itinerary:
      - {region: recovery_ward, from: "16:15", to: "16:50", activity: transfer, near: trolley}
      - {region: patient_ward, from: "16:55", to: "17:30", activity: delivering the patient, near: bed}
rationale: >-
  Incomplete schedule: nothing between 13:30 and 19:00 (5.5 h). The Recovery Ward entry says
  Dr. Sato reviews her operated patients there 16:00-17:30. Dr. Baumann is a look-alike surgeon
  in blue scrubs and cap, without a headlamp, on the emergency list in the Operating Room.
