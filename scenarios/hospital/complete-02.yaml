format: mllm-search.scenario/1
id: hospital-complete-02
title: A blood unit for Dr. Watanabe, in theatre for the afternoon hip replacement
environment: hospital
schedule_type: complete
start_time: "13:40"
time_limit_min: 45
robot_start: {region: elevator_lobby}
query: >-
  Find the surgeon Dr. Kenji Watanabe, in green scrubs with a surgical cap and a face mask, and
  deliver the cross-matched blood unit he requested for his current operation.
target:
  name: Dr. Kenji Watanabe
  appearance: {role: surgeon, clothing: green scrubs, accessories: [surgical cap, face mask]}
  itinerary:
    - {region: operating_room, from: "08:00", to: "12:00", activity: elective surgeries, near: anesthesia machine}
    - {region: staff_lounge, from: "12:05", to: "12:40", activity: lunch, near: table}
    - {region: recovery_ward, from: "12:45", to: "13:10", activity: post-op check of the morning patients, near: curtain}
    - {region: operating_room, from: "13:15", to: "15:30", activity: hip replacement, near: stretcher}
user_schedule:
  - "08:00-12:00 elective surgeries in the Operating Room"
  - "12:00-12:45 lunch in the Staff Lounge"
  - "12:45-13:15 post-op check in the Recovery Ward"
  - "13:15-15:30 hip replacement in the Operating Room"
  - "15:30-16:30 ward notes in the Doctors' Offices"
database:
  - "Operating Room booking 13:15-15:30: hip replacement, surgeon Dr. Kenji Watanabe, anesthetist Dr. Amara Obi; started on time at 13:18."
  - "Blood bank 13:30: one cross-matched unit for the hip replacement in the Operating Room ready for delivery."
  - "Recovery Ward: two patients expected from the Operating Room after 15:45."
  - "Elevator 2 maintenance 14:00-15:00."
distractors:
  - name: Dr. Felix Baumann
    appearance: {role: surgeon, clothing: green scrubs, accessories: [surgical cap]}
    itinerary:
      - {region: recovery_ward, from: "13:00", to: "14:30", activity: reviewing his patients, near: curtain}
  - name: Dr. Amara Obi
    appearance: {role: anesthetist, clothing: blue scrubs, accessories: [surgical cap, face mask]}
    itinerary:
      - {region: operating_room, from: "13:05", to: "15:40", activity: anesthesia, near: anesthesia machine}
  - name: Porter Luis Moreno
    appearance: {role: porter, clothing: navy polo shirt, accessories: [ID badge]}
    itinerary:
      - {region: main_lobby, from: "13:00", to: "14:00", activity: waiting for transport jobs, near: wheelchair}
      - {region: elevator_lobby, from: "14:05", to: "14:30", activity: collecting a delivery}
rationale: >-
  The schedule is complete: at 13:40 Dr. Watanabe is in the 13:15-15:30 hip replacement in the
  Operating Room, and the booking confirms it started on time. Dr. Baumann is a look-alike
  surgeon (green scrubs and cap but no mask) in the Recovery Ward.
