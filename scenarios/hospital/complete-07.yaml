format: mllm-search.scenario/1
id: hospital-complete-07
title: Early-morning cleaning of the Exam Rooms before the clinic opens
environment: hospital
schedule_type: complete
start_time: "07:45"
time_limit_min: 45
robot_start: {region: elevator_lobby}
query: >-
  Find the cleaner Rosa Delgado, in a grey uniform with yellow gloves and a hair net, and tell
  her that a fresh box of disinfectant wipes is waiting at the nurses' station.
target:
  name: Rosa Delgado
  appearance: {role: cleaner, clothing: grey uniform, accessories: [yellow gloves, hair net]}
  itinerary:
    - {region: main_lobby, from: "07:00", to: "07:28", activity: cleaning the lobby, near: chair}
    - {region: exam_rooms, from: "07:32", to: "08:30", activity: disinfecting the four exam rooms, near: bed}
    - {region: patient_rooms_east, from: "08:35", to: "09:30", activity: cleaning the patient rooms, near: shelf}
user_schedule:
  - "07:00-07:30 cleaning the Main Lobby"
  - "07:30-08:30 cleaning and disinfecting the Exam Rooms before the clinic opens"
  - "08:30-09:30 cleaning Patient Rooms (East)"
  - "09:30-10:00 break in the Staff Lounge"
database:
  - "Exam Rooms: closed for cleaning 07:30-08:30; first clinic appointment 08:40."
  - "Facilities rota today: Rosa Delgado (Main Lobby, Exam Rooms, Patient Rooms (East)); Piotr Zielinski (Patient Ward, Staff Lounge)."
  - "Elevator 1 out of service until 10:00."
distractors:
  - name: Piotr Zielinski
    appearance: {role: cleaner, clothing: grey uniform}
    itinerary:
      - {region: patient_ward, from: "07:00", to: "08:15", activity: cleaning the ward, near: shelf}
      - {region: staff_lounge, from: "08:20", to: "09:00", activity: cleaning the lounge, near: kitchen counter}
  - name: Porter Jamal Wright
    appearance: {role: porter, clothing: navy tunic, accessories: [ID badge]}
    itinerary:
      - {region: elevator_lobby, from: "07:30", to: "07:55", activity: waiting for the working elevator}
      - {region: main_lobby, from: "08:00", to: "08:45", activity: delivering post, near: reception desk}
  - name: Nurse Helen Ward
    appearance: {role: nurse, clothing: blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: main_lobby, from: "07:00", to: "09:00", activity: nurses' station, near: reception desk}
rationale: >-
  The complete schedule and the Exam Rooms closure notice put Rosa Delgado in the Exam Rooms from
  07:30 to 08:30. Piotr Zielinski wears the same grey uniform but no gloves or hair net and cleans
  the Patient Ward.
