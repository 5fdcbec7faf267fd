format: mllm-search.scenario/1
id: hospital-none-03
title: The porter on morning discharge duty
environment: hospital
schedule_type: none
start_time: "07:40"
time_limit_min: 45
robot_start: {region: doctors_offices}
query: >-
  Find the porter Samuel Addo, on morning discharge duty, a man in a navy uniform with a
  high-visibility vest and an ID badge, and tell him that wheelchair 4 is broken.
target:
  name: Samuel Addo
  appearance: {role: porter, clothing: navy uniform, accessories: [high-visibility vest, ID badge]}
  itinerary:
    - {region: main_lobby, from: "07:15", to: "07:58", activity: waiting with the wheelchair for discharges, near: wheelchair}
    - {region: patient_rooms_west, from: "08:03", to: "08:20", activity: collecting a patient for discharge, near: bed}
    - {region: main_lobby, from: "08:25", to: "09:00", activity: bringing the patient to the exit, near: reception desk}
database:
  - "Porter board: 07:30-08:30 morning discharges; the discharge porter waits with a wheelchair in the Main Lobby between jobs. Today: Samuel Addo."
  - "Discharge 08:00: patient Ruth Hall, Patient Rooms (West), bed 2, to be collected by the discharge porter with a wheelchair."
  - "Porter Luis Moreno: deliveries from the Elevator Lobby 07:00-09:00."
  - "Doctors' Offices: cleaning 06:30-07:15."
distractors:
  - name: Luis Moreno
    appearance: {role: porter, clothing: navy uniform, accessories: [ID badge]}
    itinerary:
      - {region: elevator_lobby, from: "07:00", to: "09:00", activity: deliveries}
  - name: Ruth Hall
    appearance: {role: patient, clothing: cardigan and trousers, accessories: [wristband, suitcase]}
    itinerary:
      - {region: patient_rooms_west, from: "06:00", to: "08:10", activity: waiting to go home, near: bed}
      - {region: main_lobby, from: "08:25", to: "09:00", activity: leaving, near: chair}
  - name: Security guard Ivan Petrov
    appearance: {role: security guard, clothing: black uniform, accessories: [high-visibility vest, radio]}
    itinerary:
      - {region: main_lobby, from: "07:00", to: "09:00", activity: entrance watch, near: reception desk}
rationale: >-
  No schedule. The porter board says the discharge porter, Samuel Addo today, waits with a
  wheelchair in the Main Lobby; the 08:00 discharge takes him to Patient Rooms (West), bed 2,
  and back. Candidates: Main Lobby (most likely at 07:40), Patient Rooms (West), Elevator Lobby.
  Luis Moreno is a look-alike porter without the vest; the guard wears a vest too.
