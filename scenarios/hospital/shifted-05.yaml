format: mllm-search.scenario/1
id: hospital-shifted-05
title: Discharge delayed; the son collecting his mother waits in the Main Lobby
environment: hospital
schedule_type: shifted
start_time: "16:10"
time_limit_min: 45
robot_start: {region: staff_lounge}
query: >-
  Find the visitor Tomasz Nowak, a man in a brown leather jacket with a backpack, and tell him
  his mother's discharge medication will be ready at about 16:50.
target:
  name: Tomasz Nowak
  appearance: {role: visitor, clothing: brown leather jacket, accessories: [backpack]}
  itinerary:
    - {region: patient_ward, from: "15:30", to: "15:55", activity: with his mother at bed 1, near: bed}
    - {region: main_lobby, from: "16:00", to: "16:55", activity: waiting for the discharge, near: chair}
    - {region: patient_ward, from: "17:00", to: "17:30", activity: collecting his mother, near: bed}
user_schedule:
  - "15:30-16:30 collect his mother Agnieszka Nowak at discharge in the Patient Ward, bed 1"
  - "16:30 leave with her by car from the Main Lobby entrance"
database:
  - "Patient Ward 15:45: discharge of Agnieszka Nowak (bed 1) delayed to about 17:00, waiting for her medication from the pharmacy."
  - "Patient Ward rule: no visitors during the 16:00-16:45 medication round; waiting visitors are asked to sit in the Main Lobby."
  - "Visitor log 15:58: Tomasz Nowak left the Patient Ward for the Main Lobby."
  - "Main Lobby: the east vending machine only takes cards."
distractors:
  - name: Mr. Stefan Hart
    appearance: {role: visitor, clothing: brown leather jacket}
    itinerary:
      - {region: main_lobby, from: "15:40", to: "16:40", activity: buying a drink and waiting, near: vending machine}
  - name: Agnieszka Nowak
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband, handbag]}
    itinerary:
      - {region: patient_ward, from: "08:00", to: "17:30", activity: waiting for discharge, near: bed}
  - name: Nurse Joan Pike
    appearance: {role: nurse, clothing: blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: patient_ward, from: "16:00", to: "16:45", activity: medication round, near: medical cart}
rationale: >-
  The schedule puts Tomasz Nowak at his mother's bed in the Patient Ward until 16:30, but the
  discharge was delayed and the ward sends visitors to the Main Lobby during the 16:00-16:45
  round; the visitor log shows him leaving for the lobby at 15:58. Stefan Hart is a look-alike
  visitor in a brown leather jacket without a backpack.
