format: mllm-search.scenario/1
id: hospital-none-02
title: A wife waiting to take her husband home after discharge
environment: hospital
schedule_type: none
start_time: "10:50"
time_limit_min: 45
robot_start: {region: elevator_lobby}
query: >-
  Find the visitor Olivia Brown, a woman in a yellow raincoat with an umbrella, who came to take
  her husband home, and tell her that his discharge is delayed by an hour.
target:
  name: Olivia Brown
  appearance: {role: visitor, clothing: yellow raincoat, accessories: [umbrella]}
  itinerary:
    - {region: main_lobby, from: "10:15", to: "10:25", activity: signing in, near: reception desk}
    - {region: patient_rooms_east, from: "10:30", to: "12:30", activity: packing with her husband at bed 1, near: bed}
database:
  - "Visitor log 10:20: Olivia Brown signed in, visiting patient Henry Brown (Patient Rooms (East), bed 1)."
  - "Henry Brown: discharge planned for 11:00, pending the pharmacy; the family may wait at the bedside."
  - "Patient Rooms (East) visiting hours 10:00-20:00."
  - "Visitor log 10:35: Mrs. June Park signed in for the Patient Ward."
distractors:
  - name: Mrs. June Park
    appearance: {role: visitor, clothing: yellow raincoat}
    itinerary:
      - {region: main_lobby, from: "10:35", to: "11:00", activity: buying a drink, near: vending machine}
      - {region: patient_ward, from: "11:05", to: "12:00", activity: visiting, near: bed}
  - name: Henry Brown
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_east, from: "08:00", to: "12:30", activity: waiting for discharge, near: bed}
  - name: Nurse Hannah Schultz
    appearance: {role: nurse, clothing: purple scrubs, accessories: [wristwatch, face mask]}
    itinerary:
      - {region: patient_rooms_east, from: "10:00", to: "11:30", activity: dressing changes, near: curtain}
rationale: >-
  No schedule. The visitor log ties Olivia Brown to her husband in Patient Rooms (East), bed 1,
  and the discharge note says families may wait at the bedside: Patient Rooms (East) is the most
  likely place, the Main Lobby (where she signed in) the other candidate. June Park in the lobby
  is a look-alike in a yellow raincoat without an umbrella.
